"""Seeing what the compiler did: result directories, the HTML report, the live WebGL2 viewer.

- `results`: `write_results(original, candidate, out_dir, name=...)` evaluates a shader and its
  band-limited version (with the supersampling curve) and writes a result directory;
  `load_results(dir)` reads one or a directory of them; `measurement_record` is the one JSON
  form of an evaluation (results.json and `eval --json`).
- `html`: `write_report(result_dir, output)`, one self-contained HTML file.
- `plot`: the error-versus-run-time plot.
- `viewer`: `write_viewer(...)`, a self-contained WebGL2 page drawing the original at 1 spp,
  ours and N-spp supersampling side by side on the evaluation plane, with one shared camera.
"""
