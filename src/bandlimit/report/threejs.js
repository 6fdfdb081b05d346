// The three.js check page (report/threejs.py writes it; docs/threejs.md). Every shader string,
// geometry parameter, camera and pixel offset comes from the page's JSON config, written by
// Python: this script only builds the three.js scene, draws jittered frames into a float
// render target and sums them. window.blThree is what the driver calls.
import * as THREE from "three";

const config = JSON.parse(document.getElementById("bl-config").textContent);
const res = config.resolution;
const renderer = new THREE.WebGLRenderer({canvas: document.getElementById("bl-canvas"),
                                          antialias: false, alpha: true});
renderer.setPixelRatio(1);
renderer.setSize(res, res, false);
renderer.setClearColor(0x000000, 0);  // alpha 0 off the surface: the coverage channel
// float32 RGBA, no filtering, no colour management: the shader's values as they are
const target = new THREE.WebGLRenderTarget(res, res, {
  type: THREE.FloatType, format: THREE.RGBAFormat, colorSpace: THREE.NoColorSpace,
  minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, depthBuffer: true});
const pixels = new Float32Array(res * res * 4);

function decode(b64) {
  const bytes = atob(b64), out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; i++) out[i] = bytes.charCodeAt(i);
  return out;
}

function encode(floats) {
  const bytes = new Uint8Array(new Float32Array(floats).buffer);
  let text = "";
  for (let i = 0; i < bytes.length; i += 0x8000) {
    text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  }
  return btoa(text);
}

// RGBA uint8 texels, row 0 at the bottom; mipmapped, trilinear, repeating: the renderer's
// upload_texture, so textureGrad and texture sample the same texels in both
function dataTexture(spec) {
  const tex = new THREE.DataTexture(decode(spec.rgba), spec.width, spec.height,
                                    THREE.RGBAFormat, THREE.UnsignedByteType);
  tex.colorSpace = THREE.NoColorSpace;
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  tex.magFilter = THREE.LinearFilter;
  tex.minFilter = THREE.LinearMipmapLinearFilter;
  tex.generateMipmaps = true;
  tex.needsUpdate = true;
  return tex;
}

const textures = Object.fromEntries(Object.entries(config.textures).map(([k, v]) => [k, dataTexture(v)]));
const builders = {
  sphere: g => new THREE.SphereGeometry(...g.args),
  torusknot: g => new THREE.TorusKnotGeometry(...g.args),
};
const scenes = {};
const materials = {};

function sceneFor(name) {
  if (!scenes[name]) {
    const g = config.geometries[name];
    const scene = new THREE.Scene();
    const mesh = new THREE.Mesh(builders[g.kind](g), new THREE.MeshBasicMaterial());
    scene.add(mesh);
    const camera = new THREE.PerspectiveCamera(g.camera.fov, 1.0, g.camera.near, g.camera.far);
    camera.position.fromArray(g.camera.position);
    camera.up.fromArray(g.camera.up);
    camera.lookAt(new THREE.Vector3().fromArray(g.camera.target));
    camera.updateMatrixWorld();
    scenes[name] = {scene, mesh, camera};
  }
  return scenes[name];
}

function materialFor(key) {
  if (!materials[key]) {
    const m = config.materials[key];
    const uniforms = {bl_scale: {value: new THREE.Vector2(0, 0)}};
    for (const t of m.textures) uniforms[t.uniform] = {value: textures[t.texture]};
    materials[key] = new THREE.ShaderMaterial({
      vertexShader: config.vertexShader, fragmentShader: m.fragment,  // the ShaderMaterial form
      uniforms, side: THREE.FrontSide});
  }
  return materials[key];
}

// The mean of one frame per offset (pixels, x right, y up), and of the even and odd frames
// apart (two independent estimates: their distance is the noise of the mean).
function accumulate(job) {
  const {scene, mesh, camera} = sceneFor(job.geometry);
  const material = materialFor(job.material);
  material.uniforms.bl_scale.value.fromArray(job.scale);
  mesh.material = material;
  const halves = [new Float64Array(pixels.length), new Float64Array(pixels.length)];
  renderer.setRenderTarget(target);
  job.offsets.forEach(([dx, dy], k) => {
    // a sub-pixel shift of the projection: setViewOffset counts y downwards
    camera.setViewOffset(res, res, dx, -dy, res, res);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.readRenderTargetPixels(target, 0, 0, res, res, pixels);
    const sum = halves[k % 2];
    for (let i = 0; i < pixels.length; i++) sum[i] += pixels[i];
  });
  camera.clearViewOffset();
  renderer.setRenderTarget(null);
  const n = job.offsets.length, even = Math.ceil(n / 2), odd = Math.floor(n / 2);
  const mean = halves[0].map((v, i) => (v + halves[1][i]) / n);
  return {mean: encode(mean), even: encode(halves[0].map(v => v / even)),
          odd: encode(odd ? halves[1].map(v => v / odd) : halves[1])};
}

// Each pixel centre's ray direction through three.js's own unprojection (for the camera test).
function rays(name, points) {
  const {camera} = sceneFor(name);
  return points.map(([x, y]) => {
    const ndc = new THREE.Vector3(2 * x / res - 1, 2 * y / res - 1, 0.5).unproject(camera);
    return ndc.sub(camera.position).normalize().toArray();
  });
}

const gl = renderer.getContext();
const info = gl.getExtension("WEBGL_debug_renderer_info");
window.blThree = {
  revision: THREE.REVISION,
  renderer: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
  accumulate, rays, ready: true,
};
