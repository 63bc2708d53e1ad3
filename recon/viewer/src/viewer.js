// pc4novis viewer: a point cloud (and an optional mesh) embedded in the page as
// base64 arrays, shown with three.js and OrbitControls. Bundled into
// ../assets/viewer.bundle.js by scripts/build_viewer.sh; the page must work from
// file:// with no network, so nothing is fetched.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

function decode(b64, Type) {
  if (!b64) return null;
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

function geometry(part) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(decode(part.positions, Float32Array), 3));
  const c = decode(part.colors, Uint8Array);
  if (c) g.setAttribute("color", new THREE.BufferAttribute(c, 3, true));
  const f = decode(part.faces, Uint32Array);
  if (f) { g.setIndex(new THREE.BufferAttribute(f, 1)); g.computeVertexNormals(); }
  return g;
}

function start() {
  const data = JSON.parse(document.getElementById("pc4novis-data").textContent);
  const host = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  // the colours are sRGB already: show them as they are (no linear -> sRGB conversion)
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.setClearColor(new THREE.Color(data.background || "#f2f2f2"));
  host.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  scene.add(sun);

  const cloudGeom = geometry(data.cloud);
  cloudGeom.computeBoundingSphere();
  const { center, radius } = cloudGeom.boundingSphere;
  const r = radius > 0 ? radius : 1;
  const pointMat = new THREE.PointsMaterial({ size: data.point_size * r, vertexColors: !!data.cloud.colors,
                                              sizeAttenuation: true });
  const cloud = new THREE.Points(cloudGeom, pointMat);
  scene.add(cloud);
  let mesh = null;
  if (data.mesh) {
    const m = data.mesh;
    mesh = new THREE.Mesh(geometry(m), new THREE.MeshStandardMaterial({
      vertexColors: !!m.colors, color: m.colors ? 0xffffff : 0xb0b0b0, side: THREE.DoubleSide, roughness: 0.9 }));
    scene.add(mesh);
  }

  const camera = new THREE.PerspectiveCamera(35, 1, r / 100, r * 100);
  const controls = new OrbitControls(camera, renderer.domElement);
  const home = () => {
    // object frame of docs/camera.md: y up, the input camera's side is +z at azimuth 0
    camera.position.set(center.x + 0.9 * r, center.y + 0.9 * r, center.z + 2.8 * r);
    controls.target.copy(center);
    controls.update();
  };
  home();

  const ui = {
    show: document.getElementById("show"), size: document.getElementById("size"),
    reset: document.getElementById("reset"), info: document.getElementById("info"),
  };
  if (!mesh) { ui.show.value = "cloud"; ui.show.disabled = true; }
  else ui.show.value = data.show || "cloud";
  const render = () => {
    sun.position.copy(camera.position);
    renderer.render(scene, camera);
  };
  const apply = () => {
    const what = ui.show.value;
    cloud.visible = what !== "mesh";
    if (mesh) mesh.visible = what !== "cloud";
    pointMat.size = data.point_size * r * Number(ui.size.value);
    render();
  };
  const resize = () => {
    const w = host.clientWidth || window.innerWidth, h = host.clientHeight || window.innerHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = "100%";
    renderer.domElement.style.height = "100%";
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    render();
  };
  ui.show.addEventListener("change", apply);
  ui.size.addEventListener("input", apply);
  ui.reset.addEventListener("click", () => { home(); render(); });
  controls.addEventListener("change", render);
  window.addEventListener("resize", resize);
  ui.info.textContent = data.info || "";
  resize();
  apply();
  // for tests and scripts: what the page shows
  window.pc4novisViewer = { ready: true, points: cloudGeom.attributes.position.count,
                            meshFaces: mesh ? mesh.geometry.index.count / 3 : 0, render };
}

try { start(); } catch (err) {
  document.getElementById("info").textContent = "viewer error: " + err.message;
  window.pc4novisViewer = { ready: false, error: String(err) };
}
