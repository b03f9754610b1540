// eyeplant view: the globe, its six cables and the gaze, from the frames the program sends over the WebSocket /ws
// (a replay: every frame at once; live: the newest state as it comes). Head frame as in eyeplant: x forward, y left,
// z up, metres; rotation vectors r = tan(rho/2) n (001 eq. 3).
"use strict";

const SLACK = 0xff00ff;  // a slack cable, dashed: a colour the tension scale never takes
const GAZE = "#00ff00";  // the gaze marker on the tangent screen
const query = new URLSearchParams(location.search);

const state = { scene: null, frames: [], live: null, index: 0, playing: false, t0: 0, states: 0 };
const status = document.getElementById("status");

// three.js
const holder = document.getElementById("scene");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
holder.appendChild(renderer.domElement);
const world = new THREE.Scene();
world.background = new THREE.Color(0x20242a);
const camera = new THREE.PerspectiveCamera(40, 1, 0.005, 2);
camera.up.set(0, 0, 1);
camera.position.set(0.19, -0.25, 0.13);  // in front, to the eye's right, above
camera.lookAt(-0.03, 0, 0);
const controls = new THREE.OrbitControls(camera, renderer.domElement);
controls.target.set(-0.03, 0, 0);
controls.update();
controls.addEventListener("change", () => draw());
world.add(new THREE.AmbientLight(0xffffff, 0.55));
const sun = new THREE.DirectionalLight(0xffffff, 0.6);
sun.position.set(1, -0.5, 1);
world.add(sun);
world.add(new THREE.AxesHelper(0.02));  // the head frame: x red (forward), y green (left), z blue (up)

function resize() {
  const w = holder.clientWidth, h = holder.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  draw();
}
window.addEventListener("resize", resize);

const eye = new THREE.Group();
world.add(eye);
const cableMeshes = [];  // per cable, a pool of cylinders (segments or dashes)
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 10);
unitCylinder.rotateX(Math.PI / 2);  // along z, then turned onto each segment with lookAt

function buildScene(s) {
  const R = s.eye_radius_m;
  eye.add(new THREE.Mesh(new THREE.SphereGeometry(R, 48, 32), new THREE.MeshLambertMaterial({ color: 0xe8e2d6 })));
  // iris, pupil and cornea: caps of spheres about the gaze axis (+x of the eye)
  const cap = (radius, angle, color, opacity, x) => {
    const m = new THREE.Mesh(new THREE.SphereGeometry(radius, 40, 12, 0, 2 * Math.PI, 0, angle),
      new THREE.MeshLambertMaterial({ color, transparent: opacity < 1, opacity }));
    m.rotation.z = -Math.PI / 2;  // the cap's pole (+y) onto +x
    m.position.x = x;
    eye.add(m);
  };
  cap(1.004 * R, 0.43, 0x3a6ea5, 1, 0);   // iris
  cap(1.008 * R, 0.17, 0x050505, 1, 0);   // pupil
  cap(0.55 * R, 1.0, 0xbfe0ff, 0.25, 0.5 * R);  // cornea
  const gaze = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(3 * R, 0, 0)]);
  eye.add(new THREE.Line(gaze, new THREE.LineBasicMaterial({ color: 0x66ff66 })));
  for (const c of s.cables) {
    const p = new THREE.Mesh(new THREE.SphereGeometry(0.0015, 12, 8), new THREE.MeshLambertMaterial({ color: 0x999999 }));
    p.position.set(...c.head_point);
    world.add(p);
    cableMeshes.push([]);
  }
  if (s.listing) {
    const plane = new THREE.Mesh(new THREE.CircleGeometry(1.7 * R, 48),
      new THREE.MeshBasicMaterial({ color: 0x88aaff, transparent: true, opacity: 0.12, side: THREE.DoubleSide, depthWrite: false }));
    plane.lookAt(new THREE.Vector3(...s.listing.normal));
    world.add(plane);
  }
  drawScale(s.tension_scale_n);
}

// Tension colour: blue (0 N) through pale yellow to red (the scene's scale).
const stops = [[44, 123, 182], [255, 255, 191], [215, 25, 28]];
function tensionRGB(T, scale) {
  const x = Math.min(Math.max(T / scale, 0), 1) * 2, i = Math.min(Math.floor(x), 1), f = x - i;
  return stops[i].map((a, k) => Math.round(a + f * (stops[i + 1][k] - a)));
}

function drawScale(scale) {
  const c = document.getElementById("scale").getContext("2d");
  for (let x = 0; x < 260; ++x) {
    const [r, g, b] = tensionRGB((x / 259) * scale, scale);
    c.fillStyle = `rgb(${r},${g},${b})`;
    c.fillRect(x, 0, 1, 14);
  }
  c.fillStyle = "#ddd";
  c.font = "11px sans-serif";
  c.fillText("0 N", 0, 28);
  c.fillText(`${scale} N`, 226, 28);
  c.fillText("tension", 110, 28);
}

// One cable: solid segments along its path, or dashes of 4 mm with 3 mm gaps when slack.
function drawCable(k, cable, scale) {
  const pool = cableMeshes[k];
  const pieces = [];
  const pts = cable.path.map((p) => new THREE.Vector3(...p));
  for (let i = 0; i + 1 < pts.length; ++i) {
    const len = pts[i].distanceTo(pts[i + 1]);
    if (!cable.slack) { pieces.push([pts[i], pts[i + 1]]); continue; }
    for (let s = 0; s < len; s += 0.007)
      pieces.push([pts[i].clone().lerp(pts[i + 1], s / len), pts[i].clone().lerp(pts[i + 1], Math.min(s + 0.004, len) / len)]);
  }
  let color = 0xbbbbbb;  // tension unknown
  if (cable.slack) color = SLACK;
  else if (cable.tension !== null) { const [r, g, b] = tensionRGB(cable.tension, scale); color = (r << 16) | (g << 8) | b; }
  while (pool.length < pieces.length) {
    const m = new THREE.Mesh(unitCylinder, new THREE.MeshBasicMaterial());
    world.add(m);
    pool.push(m);
  }
  pool.forEach((m, i) => {
    m.visible = i < pieces.length;
    if (!m.visible) return;
    const [a, b] = pieces[i];
    m.material.color.setHex(color);
    m.position.copy(a).lerp(b, 0.5);
    m.scale.set(0.0008, 0.0008, a.distanceTo(b));
    m.lookAt(b);
  });
}

// The gaze line through a flat screen one unit ahead: rightward -y, upward z (azimuth and elevation positive).
function screenPoint(r) {
  const n = Math.sqrt(1 + r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const q = new THREE.Quaternion(r[0] / n, r[1] / n, r[2] / n, 1 / n);
  const g = new THREE.Vector3(1, 0, 0).applyQuaternion(q);
  return [130 + (-g.y / g.x) * 130, 130 - (g.z / g.x) * 130];
}

function drawScreen(trace, current) {
  const c = document.getElementById("screen").getContext("2d");
  c.fillStyle = "#111";
  c.fillRect(0, 0, 260, 260);
  c.strokeStyle = "#333";
  for (const d of [-40, -30, -20, -10, 0, 10, 20, 30, 40]) {
    const x = 130 + Math.tan((d * Math.PI) / 180) * 130;
    c.beginPath(); c.moveTo(x, 0); c.lineTo(x, 260); c.moveTo(0, x); c.lineTo(260, x); c.stroke();
  }
  c.strokeStyle = "#999";
  c.beginPath();
  trace.forEach((f, i) => { const [x, y] = screenPoint(f.r); if (i) c.lineTo(x, y); else c.moveTo(x, y); });
  c.stroke();
  if (!current) return;
  const [x, y] = screenPoint(current.r);
  c.fillStyle = GAZE;
  c.beginPath(); c.arc(x, y, 5, 0, 2 * Math.PI); c.fill();
}

const names = ["IR", "MR", "SR", "LR", "IO", "SO"];
const rows = names.map((n) => {
  const tr = document.getElementById("numbers").insertRow();
  tr.insertCell().textContent = n;
  return [tr.insertCell(), tr.insertCell(), tr.insertCell()];
});
function showNumbers(f) {
  document.getElementById("t_ms").textContent = `${f.t_ms.toFixed(1)} ms`;
  document.getElementById("deg").textContent = f.deg.map((d) => d.toFixed(2)).join(", ") + " deg";
  const w = Math.hypot(...f.w) * 180 / Math.PI;
  document.getElementById("speed_deg").textContent = `${w.toFixed(1)} deg/s`;
  f.cables.forEach((c, k) => {
    rows[k][0].textContent = c.tension === null ? "—" : c.tension.toFixed(2);
    rows[k][1].textContent = c.slack === null ? "—" : c.slack ? "slack" : "";
    rows[k][1].className = c.slack ? "slack" : "";
    rows[k][2].textContent = f.u ? f.u[k].toFixed(3) : "—";
  });
}

function current() { return state.live || state.frames[state.index] || null; }

function draw() {
  const f = current();
  if (f && state.scene) {
    const n = Math.sqrt(1 + f.r[0] ** 2 + f.r[1] ** 2 + f.r[2] ** 2);
    eye.quaternion.set(f.r[0] / n, f.r[1] / n, f.r[2] / n, 1 / n);
    f.cables.forEach((c, k) => drawCable(k, c, state.scene.tension_scale_n));
    showNumbers(f);
    drawScreen(state.live ? state.trace : state.frames.slice(0, state.index + 1), f);
    status.dataset.t = f.t_ms;
  }
  renderer.render(world, camera);
}

// Replay controls
const slider = document.getElementById("time"), play = document.getElementById("play");
slider.addEventListener("input", () => { state.index = Number(slider.value); state.playing = false; play.textContent = "play"; draw(); });
play.addEventListener("click", () => {
  state.playing = !state.playing;
  if (state.playing && state.index >= state.frames.length - 1) state.index = 0;
  state.clock = performance.now();
  state.from = state.frames.length ? state.frames[state.index].t_ms : 0;
  play.textContent = state.playing ? "pause" : "play";
});
function tick(now) {
  if (state.fresh) { state.fresh = false; draw(); }
  if (state.playing && state.frames.length) {
    const t = state.from + (now - state.clock) * Number(document.getElementById("speed").value);
    while (state.index < state.frames.length - 1 && state.frames[state.index + 1].t_ms <= t) ++state.index;
    if (state.index >= state.frames.length - 1) { state.playing = false; play.textContent = "play"; }
    slider.value = state.index;
    draw();
  }
  requestAnimationFrame(tick);
}

function seek(tMs) {
  let i = 0;
  while (i < state.frames.length - 1 && state.frames[i + 1].t_ms <= tMs) ++i;
  state.index = i;
  slider.value = i;
}

const socket = new WebSocket(`ws://${location.host}/ws`);
socket.onmessage = (ev) => {
  const m = JSON.parse(ev.data);
  if (m.type === "scene") {
    state.scene = m;
    buildScene(m);
    if (m.live) status.textContent = "live: waiting for states (the robot bridge's eye_state, step sessions)";
  } else if (m.type === "frames") {
    state.frames = m.frames;
    slider.max = Math.max(0, m.frames.length - 1);
    status.dataset.frames = m.frames.length;
    status.textContent = `replay: received ${m.frames.length} frames, ${m.frames.length ? m.frames[m.frames.length - 1].t_ms : 0} ms`;
    if (query.has("t")) seek(Number(query.get("t")));
    else play.click();
    draw();
    socket.send(JSON.stringify({ frames: m.frames.length, t_ms: current() ? current().t_ms : null }));
    return;
  } else if (m.type === "state") {  // drawn at the display's rate, the newest only
    state.live = m;
    state.trace = (state.trace || []).concat([m]).slice(-2000);
    state.fresh = true;
    status.dataset.states = ++state.states;
    status.textContent = `live (${m.source}): received ${state.states} states`;
    document.getElementById("controls").style.display = "none";
    drawScreen(state.trace, m);  // the numbers and the screen at once, the 3D scene at the display's next frame
    showNumbers(m);
    if (state.states % 10 === 0) socket.send(JSON.stringify({ states: state.states, source: m.source, t_ms: m.t_ms }));
    return;
  }
  draw();
};
socket.onclose = () => { status.textContent += " (connection closed)"; };
resize();
requestAnimationFrame(tick);
