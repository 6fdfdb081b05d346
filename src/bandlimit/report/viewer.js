// bandlimit viewer: three WebGL2 panes (original at 1 spp, ours, original at N spp) of the
// evaluation plane under one shared camera. Everything it draws comes from the JSON block
// written by bandlimit/report/viewer.py: the fragment programs, the sample tables and the
// scene constants of render/scene.py. window.bandlimit is the hook the tests drive.
"use strict";
(function () {
  const DATA = JSON.parse(document.getElementById("bandlimit-data").textContent);
  const RES = DATA.resolution;
  const LABELS = {
    original: "original, 1 spp",
    ours: "band-limited (ours), 1 spp",
    supersampled: "original, N spp (Gaussian)",
  };
  const errors = [];

  function report(message) {
    errors.push(message);
    console.error(message);
  }

  // ---- the camera: View.camera of render/scene.py, operation for operation ----------------
  const DEG = Math.PI / 180; // math.radians(x) is x * (pi / 180)

  function cross(a, b) {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  }

  // An object's view (View._orbit_camera): the eye `height` from the origin at azimuth yaw and
  // elevation pitch, looking at the origin.
  function orbitCamera(view, width, height) {
    const yaw = view.yaw_deg * DEG, pitch = view.pitch_deg * DEG;
    const tanHalf = Math.tan((view.fov_deg * DEG) / 2);
    const outward = [Math.cos(pitch) * Math.cos(yaw), Math.cos(pitch) * Math.sin(yaw), Math.sin(pitch)];
    const forward = outward.map((o) => -o);
    const right = [-Math.sin(yaw), Math.cos(yaw), 0.0];
    const up = cross(right, forward);
    const a = tanHalf * (width / height);
    const sx = (2 * a) / width, sy = (2 * tanHalf) / height;
    return {
      eye: outward.map((o) => view.height * o),
      dir0: [0, 1, 2].map((i) => forward[i] - a * right[i] - tanHalf * up[i]),
      dirdx: right.map((r) => r * sx),
      dirdy: up.map((u) => u * sy),
    };
  }

  function onObject(view) {
    return view.geometry !== undefined && view.geometry !== "plane";
  }

  function camera(view, width, height) {
    if (onObject(view)) return orbitCamera(view, width, height);
    const yaw = view.yaw_deg * DEG, pitch = view.pitch_deg * DEG;
    const tanHalf = Math.tan((view.fov_deg * DEG) / 2);
    const forward = [Math.cos(pitch) * Math.cos(yaw), Math.cos(pitch) * Math.sin(yaw), -Math.sin(pitch)];
    const right = [Math.sin(yaw), -Math.cos(yaw), 0.0];
    const up = cross(right, forward);
    const aspect = width / height;
    const a = tanHalf * aspect;
    const dir0 = [0, 1, 2].map((i) => forward[i] - a * right[i] - tanHalf * up[i]);
    const sx = (2 * tanHalf * aspect) / width, sy = (2 * tanHalf) / height;
    return {
      eye: [view.origin[0], view.origin[1], view.height],
      dir0: dir0,
      dirdx: right.map((r) => r * sx),
      dirdy: up.map((u) => u * sy),
    };
  }

  // The lowest pitch that keeps the horizon `margin` pixels above the top edge: the plane
  // then fills every pane (the horizon sits tan(pitch) / tan(fov / 2) half-heights up).
  function minPitch(view, margin) {
    const tanHalf = Math.tan((view.fov_deg * DEG) / 2);
    return Math.atan(tanHalf * (1 + (2 * margin) / RES)) / DEG;
  }

  // ---- panes ---------------------------------------------------------------------------------
  function compile(gl, type, text, what) {
    const shader = gl.createShader(type);
    gl.shaderSource(shader, text);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      throw new Error(what + ": " + gl.getShaderInfoLog(shader));
    }
    return shader;
  }

  function decode(b64) {
    const raw = atob(b64);
    const bytes = new Uint8Array(raw.length);
    for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
    return bytes;
  }

  function encode(bytes) {
    let text = "";
    for (let i = 0; i < bytes.length; i += 0x8000) {
      text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    }
    return btoa(text);
  }

  class Pane {
    constructor(id, container) {
      this.id = id;
      const figure = document.createElement("figure");
      figure.className = "pane";
      this.canvas = document.createElement("canvas");
      this.canvas.width = RES;
      this.canvas.height = RES;
      this.canvas.id = "pane-" + id;
      const caption = document.createElement("figcaption");
      this.label = document.createElement("span");
      this.label.textContent = LABELS[id];
      this.timeText = document.createElement("span");
      this.timeText.className = "time";
      caption.append(this.label, this.timeText);
      figure.append(this.canvas, caption);
      container.append(figure);
      this.times = [];
      this.pending = [];
      this.gl = this.canvas.getContext("webgl2", {
        antialias: false, alpha: false, depth: false, stencil: false,
        preserveDrawingBuffer: false, powerPreference: "high-performance",
      });
      if (!this.gl) throw new Error("this browser has no WebGL2");
      this.timer = this.gl.getExtension("EXT_disjoint_timer_query_webgl2");
      this.build();
    }

    build() {
      const gl = this.gl;
      const program = gl.createProgram();
      gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, DATA.vertex, "vertex shader"));
      gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, DATA.fragments[this.id], this.id + " pane"));
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
        throw new Error(this.id + " pane: " + gl.getProgramInfoLog(program));
      }
      this.program = program;
      gl.useProgram(program);
      gl.bindVertexArray(gl.createVertexArray());
      this.loc = {};
      for (const name of ["blr_eye", "blr_dir0", "blr_dirdx", "blr_dirdy", "blr_count", "blr_sets", "blr_salt"]) {
        this.loc[name] = gl.getUniformLocation(program, name);
      }
      this.bindInputs();
      const block = gl.getUniformBlockIndex(program, "blr_samples");
      if (block !== gl.INVALID_INDEX) {
        gl.uniformBlockBinding(program, block, 0);
        this.block = gl.createBuffer();
        gl.bindBuffer(gl.UNIFORM_BUFFER, this.block);
        gl.bufferData(gl.UNIFORM_BUFFER, DATA.capacity * 16, gl.DYNAMIC_DRAW);
        gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, this.block);
        this.setSamples(DATA.spp);
      }
    }

    // Shadertoy / glslCanvas inputs and the user's uniforms, by the type the program declares;
    // samplers get their textures, mipmapped, trilinear and repeating as in the renderer.
    bindInputs() {
      const gl = this.gl, program = this.program;
      const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
      const channels = new Float32Array(12);
      let unit = 0;
      const later = [];
      for (let i = 0; i < count; i++) {
        const info = gl.getActiveUniform(program, i);
        const name = info.name.replace(/\[0\]$/, "");
        const loc = gl.getUniformLocation(program, info.name);
        if (name.startsWith("blr_") || loc === null) continue;
        if (info.type === gl.SAMPLER_2D) {
          const tex = DATA.textures[name];
          if (!tex) {
            report(this.id + " pane: no texture for sampler " + name);
            continue;
          }
          gl.activeTexture(gl.TEXTURE0 + unit);
          gl.bindTexture(gl.TEXTURE_2D, this.texture(tex));
          gl.uniform1i(loc, unit);
          const m = /^iChannel([0-3])$/.exec(name);
          if (m) channels.set([tex.width, tex.height, 1], 3 * Number(m[1]));
          unit++;
        } else if (name === "iChannelResolution") {
          later.push(loc);
        } else if (name in DATA.uniforms) {
          setUniform(gl, loc, info.type, info.size, DATA.uniforms[name]);
        }
      }
      for (const loc of later) gl.uniform3fv(loc, channels);
    }

    texture(tex) {
      const gl = this.gl;
      const t = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, tex.width, tex.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, decode(tex.data));
      gl.generateMipmap(gl.TEXTURE_2D);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
      return t;
    }

    setSamples(n) {
      const gl = this.gl, table = DATA.tables[String(n)];
      const bytes = decode(table.data);
      gl.bindBuffer(gl.UNIFORM_BUFFER, this.block);
      gl.bufferSubData(gl.UNIFORM_BUFFER, 0, bytes);
      gl.useProgram(this.program);
      gl.uniform1i(this.loc.blr_count, n);
      gl.uniform1i(this.loc.blr_sets, table.sets);
      gl.uniform1ui(this.loc.blr_salt, table.salt >>> 0);
      this.spp = n;
      this.times = [];
      this.label.textContent = LABELS.supersampled.replace("N", String(n));
    }

    draw(view) {
      const gl = this.gl, cam = camera(view, RES, RES);
      gl.viewport(0, 0, RES, RES);
      gl.useProgram(this.program);
      gl.uniform3fv(this.loc.blr_eye, cam.eye);
      gl.uniform3fv(this.loc.blr_dir0, cam.dir0);
      gl.uniform3fv(this.loc.blr_dirdx, cam.dirdx);
      gl.uniform3fv(this.loc.blr_dirdy, cam.dirdy);
      if (this.timer) {
        const q = gl.createQuery();
        gl.beginQuery(this.timer.TIME_ELAPSED_EXT, q);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        gl.endQuery(this.timer.TIME_ELAPSED_EXT);
        this.pending.push(q);
      } else {
        // no timer queries: wall clock to a one-pixel readback, which waits for the draw
        const t0 = performance.now();
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        this.record(performance.now() - t0);
      }
    }

    poll() {
      if (!this.timer) return;
      const gl = this.gl;
      const disjoint = gl.getParameter(this.timer.GPU_DISJOINT_EXT);
      while (this.pending.length) {
        const q = this.pending[0];
        if (!gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE)) break;
        if (!disjoint) this.record(gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6);
        gl.deleteQuery(q);
        this.pending.shift();
      }
    }

    record(ms) {
      this.times.push(ms);
      if (this.times.length > 30) this.times.shift();
    }

    medianMs() {
      if (!this.times.length) return null;
      const s = [...this.times].sort((a, b) => a - b);
      return s[Math.floor(s.length / 2)];
    }

    showTime() {
      const ms = this.medianMs();
      const clock = this.timer ? "GPU" : "wall";
      this.timeText.textContent = ms === null ? "" : ms.toFixed(2) + " ms (" + clock + ", median of " + this.times.length + ")";
    }

    pixels(view) {
      this.draw(view);
      const gl = this.gl, out = new Uint8Array(RES * RES * 4);
      gl.readPixels(0, 0, RES, RES, gl.RGBA, gl.UNSIGNED_BYTE, out);
      return out;
    }
  }

  // A uniform (or uniform array of `size` elements) from a list of numbers, cut or padded.
  function setUniform(gl, loc, type, size, v) {
    const setters = {
      [gl.FLOAT]: ["uniform1fv", 1], [gl.FLOAT_VEC2]: ["uniform2fv", 2],
      [gl.FLOAT_VEC3]: ["uniform3fv", 3], [gl.FLOAT_VEC4]: ["uniform4fv", 4],
      [gl.INT]: ["uniform1iv", 1], [gl.INT_VEC2]: ["uniform2iv", 2],
      [gl.INT_VEC3]: ["uniform3iv", 3], [gl.INT_VEC4]: ["uniform4iv", 4],
      [gl.BOOL]: ["uniform1iv", 1], [gl.BOOL_VEC2]: ["uniform2iv", 2],
      [gl.BOOL_VEC3]: ["uniform3iv", 3], [gl.BOOL_VEC4]: ["uniform4iv", 4],
      [gl.UNSIGNED_INT]: ["uniform1uiv", 1],
    };
    const setter = setters[type];
    if (!setter) {
      report("a uniform of GL type " + type + " cannot be set by the viewer; it stays zero");
      return;
    }
    const n = setter[1] * size, a = v.slice(0, n);
    while (a.length < n) a.push(0);
    gl[setter[0]](loc, a);
  }

  // ---- the shared camera and its controls ---------------------------------------------------
  const views = DATA.scene.views;
  let state = copyView(views[DATA.view]);
  let anchor = null; // the camera the play motion swings about
  let playStart = 0;
  let dirty = true;
  let frames = 0;
  // frames still to draw without a change: a few after loading and after a new sample count,
  // so that every pane's frame time is a median over more than its first (compiling) draw
  const TIMED_FRAMES = 10;
  let timedFrames = TIMED_FRAMES;
  const panes = [];

  function copyView(v) {
    return Object.assign({}, v, { origin: [v.origin[0], v.origin[1]] });
  }

  function drawAll() {
    for (const pane of panes) pane.draw(state);
    frames++;
    showCamera();
  }

  function showCamera() {
    const el = document.getElementById("camera");
    el.textContent = "camera: yaw " + state.yaw_deg.toFixed(1) + "\u00b0, pitch " + state.pitch_deg.toFixed(2) +
      "\u00b0, height " + state.height.toPrecision(4) + ", above (" + state.origin[0].toFixed(2) + ", " +
      state.origin[1].toFixed(2) + "); scene version " + DATA.scene.version;
  }

  // Play: dolly back and forth along the view direction while the camera sways left and right.
  const PERIOD_S = 12;
  function animate(now) {
    const t = (now - playStart) / 1000, w = (2 * Math.PI) / PERIOD_S;
    if (onObject(anchor)) { // an object: orbit it, closing in and backing off
      state.yaw_deg = anchor.yaw_deg + 60 * Math.sin(0.5 * w * t);
      state.height = anchor.height * (1 + 0.3 * Math.sin(w * t));
      return;
    }
    const yaw = anchor.yaw_deg * DEG, reach = 0.75 * anchor.height * Math.sin(w * t);
    state.origin = [anchor.origin[0] + reach * Math.cos(yaw), anchor.origin[1] + reach * Math.sin(yaw)];
    state.yaw_deg = anchor.yaw_deg + 8 * Math.sin(0.5 * w * t);
    state.pitch_deg = anchor.pitch_deg;
    state.height = anchor.height;
  }

  function setPlaying(on) {
    const button = document.getElementById("play");
    if (on && !anchor) {
      anchor = copyView(state);
      playStart = performance.now();
    } else if (!on) {
      anchor = null;
    }
    button.innerHTML = on ? "&#10074;&#10074; pause" : "&#9654; play";
    dirty = true;
  }

  // Both the camera and, while playing, the anchor it swings about turn with the controls.
  function adjust(change) {
    for (const v of anchor ? [state, anchor] : [state]) {
      change(v);
      v.pitch_deg = Math.min(89, Math.max(onObject(v) ? -89 : minPitch(v, 4), v.pitch_deg));
      v.height = Math.min(1e4, Math.max(0.05, v.height));
    }
    dirty = true;
  }

  function installControls(container) {
    let drag = null;
    container.addEventListener("pointerdown", (e) => {
      if (e.target.tagName !== "CANVAS") return;
      drag = { x: e.clientX, y: e.clientY };
      e.target.setPointerCapture(e.pointerId);
      e.target.classList.add("dragging");
    });
    container.addEventListener("pointermove", (e) => {
      if (!drag) return;
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag = { x: e.clientX, y: e.clientY };
      adjust((v) => { v.yaw_deg += 0.3 * dx; v.pitch_deg += 0.15 * dy; });
    });
    const stop = (e) => { drag = null; if (e.target.classList) e.target.classList.remove("dragging"); };
    container.addEventListener("pointerup", stop);
    container.addEventListener("pointercancel", stop);
    container.addEventListener("wheel", (e) => {
      if (e.target.tagName !== "CANVAS") return;
      e.preventDefault();
      const step = Math.sign(e.deltaY) * Math.min(Math.abs(e.deltaY), 200);
      if (e.shiftKey) adjust((v) => { v.pitch_deg += 0.02 * step; });
      else adjust((v) => { v.height *= Math.exp(0.002 * step); });
    }, { passive: false });

    const play = document.getElementById("play");
    play.addEventListener("click", () => setPlaying(!anchor));
    const viewSelect = document.getElementById("view");
    views.forEach((v, k) => {
      const o = document.createElement("option");
      o.value = String(k);
      o.textContent = k + (k < DATA.scene.train ? " (train" : " (validation") + ", yaw " + v.yaw_deg + "\u00b0)";
      viewSelect.append(o);
    });
    viewSelect.value = String(DATA.view);
    viewSelect.addEventListener("change", () => api.setView(views[Number(viewSelect.value)]));
    const sppSelect = document.getElementById("spp");
    for (const n of Object.keys(DATA.tables)) {
      const o = document.createElement("option");
      o.value = n;
      o.textContent = n + " spp";
      sppSelect.append(o);
    }
    sppSelect.value = String(DATA.spp);
    sppSelect.addEventListener("change", () => api.setSpp(Number(sppSelect.value)));
  }

  let lastShown = 0;
  function loop(now) {
    if (anchor) {
      animate(now);
      dirty = true;
    }
    if (dirty || timedFrames > 0) {
      dirty = false;
      timedFrames = Math.max(0, timedFrames - 1);
      drawAll();
    }
    for (const pane of panes) pane.poll();
    if (now - lastShown > 250) {
      for (const pane of panes) pane.showTime();
      lastShown = now;
    }
    requestAnimationFrame(loop);
  }

  function pane(id) {
    const p = panes.find((q) => q.id === id);
    if (!p) throw new Error("no pane " + id + " (panes: " + panes.map((q) => q.id).join(", ") + ")");
    return p;
  }

  const api = {
    ready: false,
    errors: errors,
    scene: DATA.scene,
    resolution: RES,
    camera: camera,
    get frames() { return frames; },
    get playing() { return anchor !== null; },
    panes: () => panes.map((p) => p.id),
    getView: () => copyView(state),
    // Set the camera to a View (the fields of render/scene.py's View) and draw; stops play.
    setView(view) {
      setPlaying(false);
      state = copyView(view);
      drawAll();
    },
    setSpp(n) {
      if (!DATA.tables[String(n)]) throw new Error("no sample table for " + n + " spp");
      pane("supersampled").setSamples(n);
      document.getElementById("spp").value = String(n);
      timedFrames = TIMED_FRAMES;
    },
    play: (on) => setPlaying(on !== false),
    // The pane drawn at the current camera: RGBA bytes, rows bottom to top, base64.
    readPixels: (id) => encode(pane(id).pixels(state)),
    frameTimes: () => Object.fromEntries(panes.map((p) => [p.id, p.medianMs()])),
  };
  window.bandlimit = api;

  try {
    const container = document.getElementById("panes");
    for (const id of Object.keys(DATA.fragments)) panes.push(new Pane(id, container));
    installControls(container);
    drawAll();
    api.ready = true;
  } catch (err) {
    report(String(err && err.message ? err.message : err));
    const box = document.createElement("div");
    box.className = "error";
    box.textContent = String(err && err.message ? err.message : err);
    document.getElementById("panes").append(box);
  }
  requestAnimationFrame(loop);
})();
