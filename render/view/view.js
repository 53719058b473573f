// The replay page of a scoutsim run: the robot in a side view (planar models) or a 3D
// view, a scrub bar, play/pause and playback speed, and plots of pitch, speed, leg
// angles, torques and each leg's phase with a cursor that follows the playback.
// Plain canvas, no libraries. Frames: log frame (x forward, y left, z up, metres).
// The URL hash seeks: view.html#t=2.5&play=0&speed=1&view=side&window=2&until=4.
"use strict";

// ---- colours (the browser test looks for the body's and the cursor's) -----------------
const COLOUR = {
  body: "#4682b4",  // steel blue, the body in the side view
  nose: "#23415a",
  upper: "#3a3a3a",
  lower: "#b9bcc0",
  toeFlight: "#202020",
  loading: "#2e9e44",
  unloading: "#e0a800",
  slip: "#d62728",
  motorClip: "#7b3fbf",
  slipClip: "#17a2b8",
  cursor: "#e000e0",
  ground: "#c9c2b4",
  groundLine: "#8f8776",
  origin: "#d03030",
  sky: "#dfe8ef",
  crash: "#555555",
};
const LEG_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#8c564b", "#e377c2", "#7f7f7f"];
const PHASE = { flight: 0, loading: 1, unloading: 2 };

// ---- the run's data ---------------------------------------------------------------------
function readJson(id) {
  const el = document.getElementById(id);
  return el ? JSON.parse(el.textContent) : null;
}

const model = readJson("model-json");
const summary = readJson("summary-json");
const run = readJson("run-json");
const col = run.columns;
const T = col.t;  // s
const N = T.length;
const t0 = T[0], t1 = T[N - 1];
const legs = model.legs.map((leg, i) => ({
  name: leg.name,
  colour: LEG_COLOURS[i % LEG_COLOURS.length],
  hip: leg.hip,                      // m, body frame (forward_m, left_m, up_m)
  rest_m: leg.rest_length_m,         // m
  toe_m: leg.toe_radius_m,           // m
  c: (name) => col[leg.name + "_" + name] || null,
}));
const is3d = !model.planar;

// ---- the terrain: one place, a list of segments (x, z) along the run ----------------------
// Today the flat floor; steps and slopes will add segments here.
const terrain = {
  segments: [{ x0_m: Math.min(...sampled(col.x), 0) - 10, z0_m: 0,
               x1_m: Math.max(...sampled(col.x), 0) + 10, z1_m: 0 }],
  height(x_m) {
    for (const s of this.segments)
      if (x_m >= s.x0_m && x_m <= s.x1_m)
        return s.z0_m + (s.z1_m - s.z0_m) * (x_m - s.x0_m) / (s.x1_m - s.x0_m || 1);
    return 0;
  },
};

function sampled(a) {  // a few values of a long column (Math.min(...a) overflows the stack)
  const out = [];
  for (let i = 0; i < a.length; i += Math.max(1, Math.floor(a.length / 500))) out.push(a[i]);
  out.push(a[a.length - 1]);
  return out;
}

// ---- the pose at a time -----------------------------------------------------------------
function indexAt(t) {  // last row at or before t
  let lo = 0, hi = N - 1;
  if (t <= T[0]) return 0;
  if (t >= T[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (T[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

const deg = Math.PI / 180;
const v = (name, i, fallback = 0) => (col[name] && col[name][i] != null ? col[name][i] : fallback);

// Body rotation as the engine has it, Ry(yaw) Rz(pitch) Rx(roll) in the engine frame
// (x forward, y up, z right); returned as a function taking engine-frame vectors.
function engineRotation(roll, pitch, yaw) {
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(roll), Math.sin(roll), Math.cos(pitch),
                                    Math.sin(pitch), Math.cos(yaw), Math.sin(yaw)];
  return ([x, y, z]) => {
    let [a, b, c] = [x, cr * y - sr * z, sr * y + cr * z];   // Rx(roll)
    [a, b] = [cp * a - sp * b, sp * a + cp * b];              // Rz(pitch)
    return [cy * a + sy * c, b, -sy * a + cy * c];            // Ry(yaw)
  };
}
const toLog = ([x, y, z]) => [x, -z, y];    // engine frame to log frame
const toEngine = ([x, y, z]) => [x, z, -y];

// The robot at row i: body centre and rotation, and each leg's hip, toe and flags.
function poseAt(i) {
  const pos = [v("x", i), v("y", i), v("z", i)];
  const R = engineRotation(v("roll_deg", i) * deg, v("pitch_deg", i) * deg, v("yaw_deg", i) * deg);
  const world = (bodyLog) => {  // a point in the body frame (log axes) to the world
    const r = toLog(R(toEngine(bodyLog)));
    return [pos[0] + r[0], pos[1] + r[1], pos[2] + r[2]];
  };
  const legPoses = legs.map((leg) => {
    const hipDeg = leg.c("hip_deg")[i], len = leg.c("len_m")[i];
    const hip = world([leg.hip.forward_m, leg.hip.left_m, leg.hip.up_m]);
    // The leg turns about the body's lateral axis: toe forward for a positive hip angle.
    const d = toLog(R([Math.sin(hipDeg * deg), -Math.cos(hipDeg * deg), 0]));
    const at = (s) => [hip[0] + d[0] * s, hip[1] + d[1] * s, hip[2] + d[2] * s];
    const flag = (name) => (leg.c(name) ? leg.c(name)[i] : 0);
    return {
      leg, hip, at, len_m: len,
      toe: at(len - leg.toe_m),
      phase: flag("phase"), slip: flag("true_slip"), motorClip: flag("motor_clip"),
      slipClip: flag("slip_clip"),
    };
  });
  return { pos, world, legs: legPoses };
}

// ---- drawing helpers --------------------------------------------------------------------
function fitCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
    return true;
  }
  return false;
}

function line(ctx, a, b, width, colour) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
}

function disc(ctx, p, r, fill, ring) {
  ctx.beginPath();
  ctx.arc(p[0], p[1], Math.max(r, 1.5), 0, 2 * Math.PI);
  ctx.fillStyle = fill;
  ctx.fill();
  if (ring) {
    ctx.lineWidth = 3;
    ctx.strokeStyle = ring;
    ctx.stroke();
  }
}

function toeColour(lp) {
  return lp.phase === PHASE.loading ? COLOUR.loading
       : lp.phase === PHASE.unloading ? COLOUR.unloading : COLOUR.toeFlight;
}

// A leg as drawn: the dark upper tube from the hip, the light lower leg sliding in it
// (so a compressed leg shows it), the toe coloured by phase, rings for slip and clipping.
function drawLeg(ctx, project, lp, pxPerM, fade) {
  const rest = lp.leg.rest_m;
  const hip = project(lp.hip), toe = project(lp.toe);
  if (!hip || !toe) return;
  const upperEnd = project(lp.at(0.55 * rest));
  const lowerStart = project(lp.at(Math.max(0, lp.len_m - 0.5 * rest)));
  if (!upperEnd || !lowerStart) return;
  ctx.globalAlpha = fade;
  line(ctx, lowerStart, toe, Math.max(2, 0.022 * pxPerM(lp.toe)), COLOUR.lower);
  line(ctx, hip, upperEnd, Math.max(3, 0.04 * pxPerM(lp.hip)), COLOUR.upper);
  disc(ctx, hip, 0.03 * pxPerM(lp.hip), COLOUR.upper, lp.motorClip ? COLOUR.motorClip : null);
  disc(ctx, toe, lp.leg.toe_m * pxPerM(lp.toe), toeColour(lp), lp.slip ? COLOUR.slip : null);
  ctx.globalAlpha = 1;
}

// ---- side view (orthographic, from the robot's right: forward to the right) ------------------
function drawSide(ctx, w, h, pose) {
  const rest_m = Math.max(...legs.map((l) => l.rest_m));
  const span_m = Math.max(1.6, 2 * (model.body.length_m + 2 * rest_m));
  const s = Math.min(w / span_m, (0.72 * h) / (rest_m + model.body.height_m + 0.15));  // px/m
  const cx = pose.pos[0], groundY = h * 0.86;
  const project = (p) => [w / 2 + (p[0] - cx) * s, groundY - p[2] * s];
  const pxPerM = () => s;
  ctx.fillStyle = COLOUR.sky;
  ctx.fillRect(0, 0, w, h);
  drawGroundSide(ctx, w, h, project, s, cx);
  const near = [], far = [];  // 3D models: the left legs are behind the body
  for (const lp of pose.legs) (lp.leg.hip.left_m > 1e-9 ? far : near).push(lp);
  for (const lp of far) drawLeg(ctx, project, lp, pxPerM, 0.45);
  const b = model.body;
  const corner = (fx, fz) => project(pose.world([fx * b.length_m / 2, 0, fz * b.height_m / 2]));
  polygon(ctx, [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)], COLOUR.body);
  const noseBack = 1 - Math.min(0.1 / b.length_m, 0.3);
  polygon(ctx, [corner(noseBack, -1), corner(1, -1), corner(1, 1), corner(noseBack, 1)],
          COLOUR.nose);
  for (const lp of near) drawLeg(ctx, project, lp, pxPerM, 1);
}

function polygon(ctx, pts, fill) {
  ctx.beginPath();
  pts.forEach((p, k) => (k ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
  ctx.closePath();
  ctx.fillStyle = fill;
  ctx.fill();
}

function drawGroundSide(ctx, w, h, project, s, cx) {
  for (const seg of terrain.segments) {
    const a = project([seg.x0_m, 0, seg.z0_m]), b = project([seg.x1_m, 0, seg.z1_m]);
    polygon(ctx, [a, b, [b[0], h], [a[0], h]], COLOUR.ground);
    line(ctx, a, b, 2, COLOUR.groundLine);
  }
  ctx.fillStyle = "#5d574b";
  ctx.font = "11px sans-serif";
  const half_m = w / s / 2;
  for (let x = Math.ceil((cx - half_m) * 2) / 2; x <= cx + half_m; x += 0.5) {
    const p = project([x, 0, terrain.height(x)]);
    const metre = Math.abs(x - Math.round(x)) < 1e-9;
    line(ctx, p, [p[0], p[1] + (metre ? 10 : 5)], 1, x === 0 ? COLOUR.origin : COLOUR.groundLine);
    if (metre) ctx.fillText(`${x.toFixed(0)} m`, p[0] + 3, p[1] + 20);
  }
}

// ---- 3D view (perspective, orbiting the body; drag to turn, wheel to zoom) ------------------
const orbit = { az: -115 * deg, el: 18 * deg, dist_m: 2.6 };

function camera3d(w, h, target) {
  const c = Math.cos(orbit.el);
  const eye = [target[0] + orbit.dist_m * c * Math.cos(orbit.az),
               target[1] + orbit.dist_m * c * Math.sin(orbit.az),
               target[2] + orbit.dist_m * Math.sin(orbit.el)];
  const f = norm(sub(target, eye)), r = norm(cross(f, [0, 0, 1])), u = cross(r, f);
  const focal = 0.9 * Math.max(w, h);
  const toCam = (p) => { const d = sub(p, eye); return [dot(d, r), dot(d, u), dot(d, f)]; };
  const screen = (q) => [w / 2 + focal * q[0] / q[2], h / 2 - focal * q[1] / q[2]];
  const project = (p) => { const q = toCam(p); return q[2] > 0.05 ? screen(q) : null; };
  // A segment cut at the near plane, so the ground's lines can pass behind the camera.
  const segment = (a, b) => {
    let qa = toCam(a), qb = toCam(b);
    const near = 0.05;
    if (qa[2] < near && qb[2] < near) return null;
    const cut = (p, q) => { const k = (near - p[2]) / (q[2] - p[2]); return p.map((x, j) => x + k * (q[j] - x)); };
    if (qa[2] < near) qa = cut(qa, qb);
    if (qb[2] < near) qb = cut(qb, qa);
    return [screen(qa), screen(qb)];
  };
  // A polygon cut at the near plane (Sutherland-Hodgman against that one plane).
  const polygon = (pts) => {
    const near = 0.05, q = pts.map(toCam), out = [];
    for (let k = 0; k < q.length; ++k) {
      const a = q[k], b = q[(k + 1) % q.length];
      if (a[2] >= near) out.push(a);
      if ((a[2] >= near) !== (b[2] >= near)) {
        const m = (near - a[2]) / (b[2] - a[2]);
        out.push(a.map((x, j) => x + m * (b[j] - x)));
      }
    }
    return out.length >= 3 ? out.map(screen) : null;
  };
  return { eye, project, segment, polygon, pxPerM: (p) => focal / Math.max(0.05, toCam(p)[2]) };
}

function drawGround3d(ctx, w, h, cam, target) {
  const reach_m = 12, y0 = target[1] - reach_m, y1 = target[1] + reach_m;
  for (const seg of terrain.segments) {
    const xa = Math.max(seg.x0_m, target[0] - reach_m), xb = Math.min(seg.x1_m, target[0] + reach_m);
    if (xa >= xb) continue;
    const za = terrain.height(xa), zb = terrain.height(xb);
    const surface = cam.polygon([[xa, y0, za], [xb, y0, zb], [xb, y1, zb], [xa, y1, za]]);
    if (surface) polygon(ctx, surface, COLOUR.ground);
    for (let x = Math.ceil(xa * 2) / 2; x <= xb; x += 0.5) {
      const s = cam.segment([x, y0, terrain.height(x)], [x, y1, terrain.height(x)]);
      const metre = Math.abs(x - Math.round(x)) < 1e-9;
      if (s) line(ctx, s[0], s[1], x === 0 ? 2 : metre ? 1.2 : 0.6, x === 0 ? COLOUR.origin : COLOUR.groundLine);
    }
    for (let y = Math.ceil(y0 * 2) / 2; y <= y1; y += 0.5) {
      const s = cam.segment([xa, y, za], [xb, y, zb]);
      if (s) line(ctx, s[0], s[1], 0.6, COLOUR.groundLine);
    }
  }
}

function draw3d(ctx, w, h, pose) {
  const target = [pose.pos[0], pose.pos[1], Math.max(0.25, pose.pos[2])];
  const cam = camera3d(w, h, target);
  const sky = ctx.createLinearGradient(0, 0, 0, h);
  sky.addColorStop(0, "#c9d9e8");
  sky.addColorStop(1, COLOUR.sky);
  ctx.fillStyle = sky;
  ctx.fillRect(0, 0, w, h);
  drawGround3d(ctx, w, h, cam, target);
  // Shadow: the body's outline dropped onto the ground.
  const b = model.body, half = [b.length_m / 2, b.width_m / 2, b.height_m / 2];
  const shadow = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([fx, fy]) => {
    const p = pose.world([fx * half[0], fy * half[1], 0]);
    return cam.project([p[0], p[1], terrain.height(p[0]) + 0.001]);
  });
  if (shadow.every((p) => p)) polygon(ctx, shadow, "rgba(60,55,45,0.35)");
  // Painter's order: legs behind the body's centre, the body's faces, legs in front.
  const depth = (p) => dot(sub(p, cam.eye), norm(sub(target, cam.eye)));
  const centreDepth = depth(pose.pos);
  const behind = pose.legs.filter((lp) => depth(lp.hip) > centreDepth);
  const front = pose.legs.filter((lp) => depth(lp.hip) <= centreDepth);
  for (const lp of behind) drawLeg(ctx, cam.project, lp, cam.pxPerM, 1);
  drawBox(ctx, cam, pose, half);
  for (const lp of front) drawLeg(ctx, cam.project, lp, cam.pxPerM, 1);
}

// The body's box, faces lit by a fixed light; back faces left out (it is convex).
function drawBox(ctx, cam, pose, half) {
  const light = norm([-0.45, -0.6, 0.7]);  // from behind the default camera, on the right
  const faces = [[0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1]];  // axis, sign
  for (const [axis, sign] of faces) {
    const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([a, b]) => {
      const c = [0, 0, 0];
      c[axis] = sign * half[axis];
      c[(axis + 1) % 3] = a * half[(axis + 1) % 3];
      c[(axis + 2) % 3] = b * half[(axis + 2) % 3];
      return pose.world(c);
    });
    const centre = pose.world([0, 0, 0].map((_, k) => (k === axis ? sign * half[axis] : 0)));
    const n = norm(sub(centre, pose.pos));
    if (dot(n, sub(cam.eye, centre)) <= 0) continue;
    const p = corners.map(cam.project);
    if (!p.every((q) => q)) continue;
    const front = axis === 0 && sign > 0;
    const lit = 0.6 + 0.4 * Math.max(0, dot(n, light));
    polygon(ctx, p, shade(front ? COLOUR.nose : COLOUR.body, lit));
  }
}

function shade(hex, k) {
  const n = parseInt(hex.slice(1), 16);
  const c = [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((x) => Math.round(Math.min(255, x * k)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => { const l = Math.hypot(...a) || 1; return a.map((x) => x / l); };

// ---- plots ----------------------------------------------------------------------------
// Each panel: a title with its unit, series against time; the phase strip marks slip
// and clipping. Drawn once into a cache; each frame adds the cursor.
function panels() {
  const first = (a, b) => (legs[0].c(a) ? a : b);
  const perLeg = (name, title, dashed) => ({
    title, series: legs.filter((l) => l.c(name)).map((l) => ({ label: l.name, data: l.c(name), colour: l.colour })),
    dashed,
  });
  const list = [
    { title: "pitch [deg]", series: [{ label: "pitch", data: col.pitch_deg, colour: "#333" }] },
    { title: "forward speed [m/s]", series: [{ label: "speed", data: col.forward_mps, colour: "#333" }] },
    { title: "body height [m]", series: [{ label: "height", data: col.z, colour: "#333" }] },
    perLeg(first("leg_deg", "hip_deg"), first("leg_deg", "hip_deg") === "leg_deg"
      ? "leg angle from the vertical [deg]" : "hip angle [deg]"),
    perLeg("torque_nm", "applied hip torque [N m]"),
  ];
  return list.filter((p) => p.series.length && p.series.every((s) => s.data));
}

const plotLayout = { left: 76, right: 14, top: 8, gap: 26, title: 16, minPanel: 56, phaseRow: 18 };

// px: the plots' height below which panels would be too short to read (the page scrolls).
function plotsMinHeight(count) {
  const L = plotLayout;
  return L.top + count * (L.minPanel + L.title + L.gap) + legs.length * L.phaseRow + 50;
}

function layoutPlots(w, h, list) {
  const L = plotLayout;
  const phaseH = legs.length * L.phaseRow + 22;
  const usable = h - L.top - phaseH - list.length * L.gap - 22;
  const ph = Math.max(L.minPanel + L.title, usable / list.length);
  let y = L.top;
  const boxes = list.map((p) => {
    const box = { ...p, x: L.left, y: y + 16, w: w - L.left - L.right, h: ph - 16 };
    y += ph + L.gap;
    return box;
  });
  const phase = { x: L.left, y: y + 14, w: w - L.left - L.right, h: legs.length * L.phaseRow };
  return { boxes, phase };
}

// The plots' time span: the whole run, or a window of `width_s` around the cursor.
const span = { a: t0, b: t1, i0: 0, i1: N - 1, width_s: 0 };

function spanAround(t) {
  const w = span.width_s;
  if (!(w > 0) || w >= t1 - t0) return [t0, t1];
  const a = Math.min(Math.max(t0, t - w / 2), t1 - w);
  return [a, a + w];
}

function setSpan(a, b) {
  span.a = a;
  span.b = b;
  span.i0 = Math.max(0, indexAt(a) - 1);
  span.i1 = Math.min(N - 1, indexAt(b) + 1);
}

const tx = (box, t) => box.x + ((t - span.a) / (span.b - span.a || 1)) * box.w;

function niceStep(range, count) {
  const raw = range / count, p = Math.pow(10, Math.floor(Math.log10(raw)));
  return [1, 2, 5, 10].map((k) => k * p).find((s) => s >= raw) || raw;
}

// The lowest and highest value of a whole series (the axes stay put as a window moves).
function extent(data) {
  if (!data.extent) {
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < data.length; ++i) {
      const x = data[i];
      if (x == null) continue;
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
    data.extent = [lo, hi];
  }
  return data.extent;
}

function drawPanel(ctx, box) {
  let lo = Infinity, hi = -Infinity;
  for (const s of box.series) {
    const [a, b] = extent(s.data);
    lo = Math.min(lo, a);
    hi = Math.max(hi, b);
  }
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const pad = 0.06 * (hi - lo);
  lo -= pad; hi += pad;
  box.lo = lo; box.hi = hi;
  const y = (val) => box.y + box.h - ((val - lo) / (hi - lo)) * box.h;
  ctx.fillStyle = "#fff";
  ctx.fillRect(box.x, box.y, box.w, box.h);
  ctx.strokeStyle = "#bbb";
  ctx.lineWidth = 1;
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w - 1, box.h - 1);
  ctx.fillStyle = "#444";
  ctx.font = "11px sans-serif";
  ctx.textAlign = "right";
  const step = niceStep(hi - lo, Math.max(3, Math.min(5, Math.floor(box.h / 18))));
  for (let g = Math.ceil(lo / step) * step; g <= hi; g += step) {
    const gy = Math.round(y(g)) + 0.5;
    line(ctx, [box.x, gy], [box.x + box.w, gy], 1, Math.abs(g) < step / 1e6 ? "#999" : "#eee");
    ctx.fillText(String(+g.toFixed(6)), box.x - 5, gy + 4);
  }
  ctx.textAlign = "left";
  ctx.font = "bold 12px sans-serif";
  ctx.fillText(box.title, box.x, box.y - 5);
  ctx.save();
  ctx.beginPath();
  ctx.rect(box.x, box.y, box.w, box.h);
  ctx.clip();
  for (const s of box.series) traceSeries(ctx, box, s.data, y, s.colour);
  ctx.restore();
}

// A series as a path point by point; where points are denser than pixels, as one bar a
// pixel column from its lowest to its highest value, the column before's last included
// so that the bars join (the same picture; a stroked zigzag is slow to rasterise).
function traceSeries(ctx, box, data, y, colour) {
  if (span.i1 - span.i0 <= 3 * box.w) {
    ctx.strokeStyle = colour;
    ctx.lineWidth = 1.2;
    ctx.beginPath();
    let pen = false;
    for (let i = span.i0; i <= span.i1; ++i) {
      const val = data[i];
      if (val == null) { pen = false; continue; }
      if (pen) ctx.lineTo(tx(box, T[i]), y(val)); else ctx.moveTo(tx(box, T[i]), y(val));
      pen = true;
    }
    ctx.stroke();
    return;
  }
  ctx.fillStyle = colour;
  let column = null, lo = 0, hi = 0, last = null;
  const flush = () => {
    if (column != null) ctx.fillRect(column, y(hi) - 0.6, 1.2, Math.max(1.2, y(lo) - y(hi) + 0.6));
    column = null;
  };
  for (let i = span.i0; i <= span.i1; ++i) {
    const val = data[i];
    if (val == null) { flush(); last = null; continue; }
    const c = Math.floor(tx(box, T[i]));
    if (c !== column) {
      flush();
      column = c;
      lo = hi = last != null ? last : val;
    }
    if (val < lo) lo = val;
    if (val > hi) hi = val;
    last = val;
  }
  flush();
}

// Calls draw(xa, xb) for each run of rows where test(i) holds, runs closer than a pixel
// merged: one rectangle for what the eye sees as one mark.
function eachRun(box, test, draw) {
  let start = -1, pending = null;
  const end = span.i1 + 1;
  for (let i = span.i0; i <= end; ++i) {
    const on = i < end && test(i);
    if (on && start < 0) start = i;
    if (!on && start >= 0) {
      const xa = tx(box, T[start]), xb = Math.max(xa + 1, tx(box, i < N ? T[i] : t1));
      if (pending && xa <= pending[1] + 1) pending[1] = xb;
      else { if (pending) draw(pending[0], pending[1]); pending = [xa, xb]; }
      start = -1;
    }
  }
  if (pending) draw(pending[0], pending[1]);
}

// One row per leg: loading and unloading as coloured bars (flight blank), and marks for
// a true slip (red, above), the motor region clipping the torque (purple, below) and slip
// prevention acting (teal, below).
function drawPhases(ctx, box) {
  ctx.font = "bold 12px sans-serif";
  ctx.fillStyle = "#444";
  ctx.fillText("leg phase, slip and clipping", box.x, box.y - 5);
  const rowH = plotLayout.phaseRow;
  legs.forEach((leg, k) => {
    const y = box.y + k * rowH;
    ctx.fillStyle = "#fff";
    ctx.fillRect(box.x, y, box.w, rowH - 2);
    ctx.fillStyle = "#444";
    ctx.font = "11px sans-serif";
    ctx.textAlign = "right";
    ctx.fillText(leg.name, box.x - 5, y + rowH - 6);
    ctx.textAlign = "left";
    const phase = leg.c("phase"), slip = leg.c("true_slip"), motor = leg.c("motor_clip");
    const slipClip = leg.c("slip_clip");
    const bar = (colour, y0, hgt) => (xa, xb) => { ctx.fillStyle = colour; ctx.fillRect(xa, y0, xb - xa, hgt); };
    if (phase) {
      eachRun(box, (i) => phase[i] === PHASE.loading, bar(COLOUR.loading, y + 4, rowH - 10));
      eachRun(box, (i) => phase[i] === PHASE.unloading, bar(COLOUR.unloading, y + 4, rowH - 10));
    }
    if (slip) eachRun(box, (i) => slip[i] > 0, bar(COLOUR.slip, y, 4));
    if (motor) eachRun(box, (i) => motor[i] > 0, bar(COLOUR.motorClip, y + rowH - 6, 2));
    if (slipClip) eachRun(box, (i) => slipClip[i] > 0, bar(COLOUR.slipClip, y + rowH - 4, 2));
  });
  // The time axis under the strip.
  ctx.fillStyle = "#444";
  ctx.font = "11px sans-serif";
  ctx.textAlign = "center";
  const step = niceStep(span.b - span.a || 1, 10);
  for (let t = Math.ceil(span.a / step) * step; t <= span.b + 1e-9; t += step)
    ctx.fillText(String(+t.toFixed(6)), tx(box, t), box.y + box.h + 12);
  ctx.fillText("time [s]", box.x + box.w / 2, box.y + box.h + 26);
  ctx.textAlign = "left";
}

// ---- the page -------------------------------------------------------------------------
const ui = {
  scene: document.getElementById("scene"),
  plots: document.getElementById("plots"),
  play: document.getElementById("play"),
  scrub: document.getElementById("scrub"),
  time: document.getElementById("time"),
  speed: document.getElementById("speed"),
  mode: document.getElementById("mode"),
  window: document.getElementById("window"),
};
const state = { t: t0, playing: false, speed: 1, until: null, mode: is3d ? "3d" : "side", last: 0 };
let plotCache = null, plotGeometry = null;

function drawPlots() {
  const canvas = ui.plots, ctx = canvas.getContext("2d");
  const [a, b] = spanAround(state.t);
  const moved = a !== span.a || b !== span.b;
  if (fitCanvas(canvas) || !plotCache || moved) {
    setSpan(a, b);
    const dpr = window.devicePixelRatio || 1;
    plotCache = document.createElement("canvas");
    plotCache.width = canvas.width;
    plotCache.height = canvas.height;
    const c = plotCache.getContext("2d");
    c.scale(dpr, dpr);
    c.fillStyle = "#f6f6f3";
    c.fillRect(0, 0, canvas.width, canvas.height);
    plotGeometry = layoutPlots(canvas.width / dpr, canvas.height / dpr, panels());
    for (const box of plotGeometry.boxes) drawPanel(c, box);
    drawPhases(c, plotGeometry.phase);
    const crash_s = summary && summary.crashed ? summary.crash_time_s : null;
    if (crash_s != null && crash_s >= span.a && crash_s <= span.b)
      for (const box of [...plotGeometry.boxes, plotGeometry.phase]) {
        const x = tx(box, crash_s);
        c.setLineDash([4, 3]);
        line(c, [x, box.y], [x, box.y + box.h], 1, COLOUR.crash);
        c.setLineDash([]);
      }
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(plotCache, 0, 0);
  const dpr = window.devicePixelRatio || 1;
  ctx.scale(dpr, dpr);
  const i = indexAt(state.t);
  // The cursor: whole pixels, so that its colour is exact where it is drawn.
  ctx.fillStyle = COLOUR.cursor;
  for (const box of [...plotGeometry.boxes, plotGeometry.phase])
    ctx.fillRect(Math.round(tx(box, state.t)) - 1, box.y, 2, box.h);
  ctx.font = "11px sans-serif";
  ctx.textAlign = "right";
  for (const box of plotGeometry.boxes) {
    const text = box.series.map((s) => `${box.series.length > 1 ? s.label + " " : ""}${fmt(s.data[i])}`).join("   ");
    ctx.fillStyle = "#222";
    ctx.fillText(text, box.x + box.w, box.y - 5);
  }
  ctx.textAlign = "left";
}

const fmt = (x) => (x == null ? "-" : (+x).toFixed(Math.abs(x) >= 100 ? 1 : 2));

function drawScene() {
  const canvas = ui.scene, ctx = canvas.getContext("2d");
  fitCanvas(canvas);
  const dpr = window.devicePixelRatio || 1;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const w = canvas.width / dpr, h = canvas.height / dpr;
  const i = indexAt(state.t), pose = poseAt(i);
  if (state.mode === "3d") draw3d(ctx, w, h, pose); else drawSide(ctx, w, h, pose);
  ctx.fillStyle = "rgba(255,255,255,0.78)";
  ctx.fillRect(8, 8, 250, 48);
  ctx.fillStyle = "#222";
  ctx.font = "12px monospace";
  ctx.fillText(`t ${T[i].toFixed(3)} s   x ${v("x", i).toFixed(2)} m`, 14, 24);
  ctx.fillText(`speed ${v("forward_mps", i).toFixed(2)} m/s  pitch ${v("pitch_deg", i).toFixed(1)} deg`, 14, 40);
  if (v("body_contact", i)) { ctx.fillStyle = COLOUR.slip; ctx.fillText("body on the ground", 14, 70); }
}

function render() {
  const start = performance.now();
  drawScene();
  drawPlots();
  ui.time.textContent = `${state.t.toFixed(3)} / ${t1.toFixed(3)} s`;
  ui.scrub.value = String(state.t);
  ui.play.textContent = state.playing ? "Pause" : "Play";
  // What was drawn and how long it took (ms), for a test or a measurement to read.
  document.body.dataset.t = state.t.toFixed(4);
  document.body.dataset.frameMs = (performance.now() - start).toFixed(1);
}

function seek(t) {
  state.t = Math.min(t1, Math.max(t0, Number.isFinite(t) ? t : t0));
  render();
}

function setPlaying(on) {
  state.playing = on && state.t < t1;
  state.last = performance.now();
  if (!state.playing) shareMoment();
  render();
  if (state.playing) setTimeout(frame, 16);
}

// Playback by timers, not animation frames: headless browsers and hidden tabs run them too.
function frame() {
  if (!state.playing) return;
  const now = performance.now();
  let t = state.t + ((now - state.last) / 1000) * state.speed;
  state.last = now;
  const stop = state.until != null ? Math.min(state.until, t1) : t1;
  if (t >= stop) { t = stop; state.playing = false; state.until = null; }
  seek(t);
  if (state.playing) setTimeout(frame, 16); else setPlaying(false);
}

// view.html#t=2.5&play=0&speed=1&view=side&window=2&until=4
function readHash() {
  const p = new URLSearchParams(location.hash.replace(/^#/, ""));
  if (p.has("speed")) {
    const s = parseFloat(p.get("speed"));
    if (s > 0) { state.speed = s; ui.speed.value = String(s); }
  }
  if (p.has("window")) {
    span.width_s = Math.max(0, parseFloat(p.get("window")) || 0);
    ui.window.value = String(span.width_s);
  }
  if (p.has("view") && is3d && ["3d", "side"].includes(p.get("view"))) state.mode = p.get("view");
  ui.mode.value = state.mode;
  state.until = p.has("until") ? parseFloat(p.get("until")) : null;
  seek(p.has("t") ? parseFloat(p.get("t")) : t0);
  setPlaying(p.get("play") === "1");
}

function shareMoment() {
  const hash = `#t=${state.t.toFixed(3)}&play=0&speed=${state.speed}` +
    (span.width_s > 0 ? `&window=${span.width_s}` : "") + (is3d ? `&view=${state.mode}` : "");
  history.replaceState(null, "", hash);
}

function wire() {
  ui.plots.style.minHeight = `${plotsMinHeight(panels().length)}px`;
  ui.scrub.min = String(t0);
  ui.scrub.max = String(t1);
  ui.play.onclick = () => setPlaying(!state.playing);
  ui.scrub.oninput = () => { state.until = null; seek(parseFloat(ui.scrub.value)); };
  ui.scrub.onchange = () => { if (!state.playing) shareMoment(); };
  ui.speed.onchange = () => { state.speed = parseFloat(ui.speed.value); };
  ui.mode.onchange = () => { state.mode = ui.mode.value; render(); };
  ui.window.onchange = () => { span.width_s = parseFloat(ui.window.value); render(); };
  if (!is3d) document.getElementById("mode-label").style.display = "none";
  window.addEventListener("hashchange", readHash);
  window.addEventListener("resize", render);
  window.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
    if (e.key === "ArrowRight" || e.key === "ArrowLeft") {
      e.preventDefault();
      seek(state.t + (e.key === "ArrowRight" ? 0.01 : -0.01));
      shareMoment();
    }
  });
  ui.plots.addEventListener("click", (e) => {
    const rect = ui.plots.getBoundingClientRect(), box = plotGeometry.phase;
    seek(span.a + ((e.clientX - rect.left - box.x) / box.w) * (span.b - span.a));
    shareMoment();
  });
  let drag = null;
  ui.scene.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { drag = null; });
  window.addEventListener("mousemove", (e) => {
    if (!drag || state.mode !== "3d") return;
    orbit.az -= (e.clientX - drag[0]) * 0.01;
    orbit.el = Math.min(1.4, Math.max(0.02, orbit.el + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    render();
  });
  ui.scene.addEventListener("wheel", (e) => {
    if (state.mode !== "3d") return;
    e.preventDefault();
    orbit.dist_m = Math.min(20, Math.max(0.8, orbit.dist_m * Math.exp(e.deltaY * 0.001)));
    render();
  }, { passive: false });
}

function describe() {
  const scenario = summary && summary.scenario ? summary.scenario : "a run";
  document.title = `scoutsim replay: ${scenario}`;
  document.getElementById("title").textContent = scenario;
  const bits = [`model ${model.name} (${is3d ? "3D" : "planar"}, ${legs.length} leg${legs.length > 1 ? "s" : ""})`,
                `${(t1 - t0).toFixed(2)} s`];
  if (summary && summary.mean_speed_mps != null) bits.push(`${summary.mean_speed_mps.toFixed(2)} m/s over the second half`);
  if (summary && summary.crashed) bits.push(`crashed at ${(+summary.crash_time_s).toFixed(3)} s: ${summary.crash_reason}`);
  document.getElementById("info").textContent = bits.join(", ");
  const key = (c, text) => `<span class="key" style="background:${c}"></span>${text}`;
  document.getElementById("legend").innerHTML =
    legs.map((l) => key(l.colour, l.name)).join("") + " &nbsp; phase: " +
    key(COLOUR.loading, "loading") + key(COLOUR.unloading, "unloading") + " (flight blank)" +
    key(COLOUR.slip, "slip (toe sliding &gt; 5 cm/s)") + key(COLOUR.motorClip, "motor region clipped the torque") +
    key(COLOUR.slipClip, "slip prevention acted") + key(COLOUR.cursor, "now") +
    " &nbsp; In the scene: the toe's colour is its phase; a red ring a slip, a purple ring at the hip a clipped torque.";
}

describe();
wire();
readHash();
document.body.dataset.readyMs = performance.now().toFixed(0);  // from the page's start
