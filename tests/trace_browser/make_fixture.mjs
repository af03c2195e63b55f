// Builds the fixture traces of the HTML stepper's browser test:
//
//   node make_fixture.mjs [OUTPUT_DIR]     (default: this script's folder)
//
// writes fixture_trace.json and fixture_trace_capped.json. The scene is tiny (32x24) but goes
// through a real, if simplified, pipeline written here, so the trace is consistent with itself:
// frustum projection, viewport, 24.8 fixed-point snapping, back-face culling, clipping against the
// six frustum planes, edge-function rasterization of the (clipped) convex polygon, screen-space
// interpolation, a GL_LESS depth test, one directional light for the second draw, and PNG frames
// after every primitive. It is not fixpipe: exact coverage rules do not matter for the viewer.
//
// The scene: draw 0 (glBegin/glEnd, GL_TRIANGLES, lighting off) has a large Gouraud triangle and a
// clockwise one that GL_BACK culling removes; draw 1 (glDrawArrays, lit) has a nearer orange
// triangle and a purple one that crosses the left frustum plane, so it is clipped, and lies behind
// the others, so the depth test rejects some of its fragments.
// The capped variant records only the first 3 primitives (limit 3), as the writer does when the
// recording limit is hit, and keeps a frame for every other primitive only.
import { writeFileSync } from 'node:fs';
import { deflateSync } from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const W = 32;
const H = 24;
const CLEAR = [40, 44, 52, 0]; // alpha 0, as glClearColor(r, g, b, 0) leaves it

// ---------------------------------------------------------------- small maths
const mat4Mul = (a, b) => {
  // column-major 4x4, like GL
  const r = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let rr = 0; rr < 4; rr++)
      for (let k = 0; k < 4; k++) r[c * 4 + rr] += a[k * 4 + rr] * b[c * 4 + k];
  return r;
};
const mat4Vec = (m, v) => [0, 1, 2, 3].map((r) => m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3]);
const translate = (x, y, z) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
const rotateY = (deg) => {
  const a = (deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1];
};
const frustum = (l, r, b, t, n, f) => [
  (2 * n) / (r - l), 0, 0, 0,
  0, (2 * n) / (t - b), 0, 0,
  (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1,
  0, 0, (-2 * f * n) / (f - n), 0,
];
const normalize = (v) => {
  const l = Math.hypot(...v);
  return v.map((x) => x / l);
};
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const lerp = (a, b, t) => a.map((x, i) => x + (b[i] - x) * t);
const clamp01 = (x) => Math.min(1, Math.max(0, x));
const to8 = (x) => Math.round(clamp01(x) * 255);
// Rounded like a float printed by the C++ writer.
const f = (x) => (Number.isInteger(x) ? x : Number(x.toPrecision(7)));
const fv = (v) => v.map(f);

const PROJECTION = frustum(-0.4, 0.4, -0.3, 0.3, 1, 10);

// ---------------------------------------------------------------- the scene
const LIGHT_DIR = normalize([0.3, 0.4, 1.0]); // eye space, directional
const SCENE_AMBIENT = [0.2, 0.2, 0.2, 1];

const draws = [
  {
    call: 'glEnd', mode: 'GL_TRIANGLES', lighting: false,
    modelview: translate(0, 0, -4),
    vertices: [
      { p: [-1.2, -0.9, 0], c: [1, 0.15, 0.1, 1] },
      { p: [1.0, -0.8, 0], c: [0.1, 0.85, 0.2, 1] },
      { p: [-0.2, 1.0, 0], c: [0.15, 0.3, 1, 1] },
      // clockwise: culled
      { p: [0.2, 0.2, 0.3], c: [1, 1, 1, 1] },
      { p: [0.6, 1.0, 0.3], c: [1, 1, 1, 1] },
      { p: [1.3, 0.3, 0.3], c: [1, 1, 1, 1] },
    ],
  },
  {
    call: 'glDrawArrays', mode: 'GL_TRIANGLES', lighting: true,
    modelview: mat4Mul(translate(0, 0, -4), rotateY(10)),
    vertices: [
      { p: [-0.5, -0.6, 0.5], n: [-0.3, 0, 1], m: [1, 0.6, 0.2, 1] },
      { p: [1.1, -0.2, 0.5], n: [0.3, 0.2, 1], m: [1, 0.6, 0.2, 1] },
      { p: [0.3, 0.9, 0.5], n: [0, -0.3, 1], m: [1, 0.6, 0.2, 1] },
      // crosses the left plane (x >= -w): clipped
      { p: [-2.6, -0.5, -0.5], n: [0, 0, 1], m: [0.55, 0.3, 0.95, 1] },
      { p: [0.0, -1.0, -0.5], n: [0.2, 0, 1], m: [0.55, 0.3, 0.95, 1] },
      { p: [-0.6, 0.6, -0.5], n: [0, 0.2, 1], m: [0.55, 0.3, 0.95, 1] },
    ],
  },
];

// ---------------------------------------------------------------- vertex stage
function lightVertex(nEye, material) {
  const nDotL = Math.max(0, dot3(nEye, LIGHT_DIR));
  const ambient = material.map((m, i) => (i < 3 ? m * 0.2 : 0));
  const diffuse = material.map((m, i) => (i < 3 ? m * 0.8 * nDotL : 0));
  const sceneAmbient = material.map((m, i) => (i < 3 ? m * SCENE_AMBIENT[i] : 0));
  const sum = [0, 1, 2].map((i) => clamp01(sceneAmbient[i] + ambient[i] + diffuse[i]));
  sum.push(material[3]);
  return {
    color: sum,
    lighting: {
      model: { local_viewer: false, two_side: false, scene_ambient: SCENE_AMBIENT },
      emission: [0, 0, 0, 1],
      scene_ambient_term: fv(sceneAmbient),
      lights: [
        {
          light: 0, type: 'directional', direction_eye: fv(LIGHT_DIR),
          n_dot_l: f(nDotL), attenuation: 1, spot: 1,
          ambient: fv(ambient), diffuse: fv(diffuse), specular: [0, 0, 0, 0],
        },
      ],
      clamped_sum: fv(sum),
    },
  };
}

function transformVertex(draw, v, index) {
  const object = [...v.p, 1];
  const eye = mat4Vec(draw.modelview, object);
  const clip = mat4Vec(PROJECTION, eye);
  const out = { index, object, eye, clip };
  if (draw.lighting) {
    // The modelview here is a rotation + translation: its upper 3x3 transforms normals.
    const m = draw.modelview;
    const n = normalize(v.n);
    out.eye_normal = normalize([0, 1, 2].map((r) => m[r] * n[0] + m[4 + r] * n[1] + m[8 + r] * n[2]));
    const lit = lightVertex(out.eye_normal, v.m);
    out.color = lit.color;
    out.lighting = lit.lighting;
  } else {
    out.eye_normal = [0, 0, 1];
    out.color = v.c;
  }
  return out;
}

function toWindow(clip) {
  const ndc = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
  const window = [((ndc[0] + 1) * W) / 2, ((ndc[1] + 1) * H) / 2, (ndc[2] + 1) / 2];
  return { ndc, window, fixed: [Math.round(window[0] * 256), Math.round(window[1] * 256)] };
}

// ---------------------------------------------------------------- clipping
const PLANES = [
  { name: 'x>=-w', d: (c) => c[0] + c[3] },
  { name: 'x<=w', d: (c) => c[3] - c[0] },
  { name: 'y>=-w', d: (c) => c[1] + c[3] },
  { name: 'y<=w', d: (c) => c[3] - c[1] },
  { name: 'z>=-w', d: (c) => c[2] + c[3] },
  { name: 'z<=w', d: (c) => c[3] - c[2] },
];

// Sutherland-Hodgman on a polygon of {clip, color, from, to, t, original}.
function clipPolygon(poly) {
  const planes = [];
  const created = [];
  for (const plane of PLANES) {
    if (poly.every((v) => plane.d(v.clip) >= 0)) continue;
    planes.push(plane.name);
    const out = [];
    for (let i = 0; i < poly.length; i++) {
      const a = poly[i], b = poly[(i + 1) % poly.length];
      const da = plane.d(a.clip), db = plane.d(b.clip);
      if (da >= 0) out.push(a);
      if (da >= 0 !== db >= 0) {
        const t = da / (da - db);
        const v = { clip: lerp(a.clip, b.clip, t), color: lerp(a.color, b.color, t), t, from: a.id, to: b.id, id: 100 + created.length };
        created.push(v);
        out.push(v);
      }
    }
    poly = out;
  }
  return { poly, planes, created };
}

// ---------------------------------------------------------------- rasterization
function edgesOf(fixedPts, x0, y0) {
  // Edge i goes from point i to point i+1 (counter-clockwise polygon): inside is c > 0.
  // c is the value at the centre of pixel (x0, y0) in 24.8 x 24.8 units; dcdx, dcdy per pixel.
  const edges = [];
  for (let i = 0; i < fixedPts.length; i++) {
    const [xa, ya] = fixedPts[i], [xb, yb] = fixedPts[(i + 1) % fixedPts.length];
    const cx = x0 * 256 + 128, cy = y0 * 256 + 128;
    const c = (xb - xa) * (cy - ya) - (yb - ya) * (cx - xa);
    edges.push({ c, dcdx: -(yb - ya) * 256, dcdy: (xb - xa) * 256 });
  }
  return edges;
}

function rasterizePolygon(winPts) {
  // winPts: [{fixed:[X,Y], window:[x,y,z], color}] counter-clockwise, convex.
  const xs = winPts.map((p) => p.fixed[0] / 256), ys = winPts.map((p) => p.fixed[1] / 256);
  const bx0 = Math.max(0, Math.floor(Math.min(...xs))), bx1 = Math.min(W - 1, Math.ceil(Math.max(...xs)));
  const by0 = Math.max(0, Math.floor(Math.min(...ys))), by1 = Math.min(H - 1, Math.ceil(Math.max(...ys)));
  const edges = edgesOf(winPts.map((p) => p.fixed), bx0, by0);
  const frags = [];
  for (let y = by0; y <= by1; y++) {
    for (let x = bx0; x <= bx1; x++) {
      const inside = edges.every((e) => {
        const c = e.c + e.dcdx * (x - bx0) + e.dcdy * (y - by0);
        return c > 0 || (c === 0 && (e.dcdy < 0 || (e.dcdy === 0 && e.dcdx > 0)));
      });
      if (!inside) continue;
      // Interpolate in the fan triangle (0, i, i+1) that holds the pixel centre.
      const px = x + 0.5, py = y + 0.5;
      for (let i = 1; i + 1 < winPts.length; i++) {
        const a = winPts[0], b = winPts[i], c = winPts[i + 1];
        const area = (b.window[0] - a.window[0]) * (c.window[1] - a.window[1]) - (c.window[0] - a.window[0]) * (b.window[1] - a.window[1]);
        const wb = ((px - a.window[0]) * (c.window[1] - a.window[1]) - (c.window[0] - a.window[0]) * (py - a.window[1])) / area;
        const wc = ((b.window[0] - a.window[0]) * (py - a.window[1]) - (px - a.window[0]) * (b.window[1] - a.window[1])) / area;
        const wa = 1 - wb - wc;
        if (wa < -1e-6 || wb < -1e-6 || wc < -1e-6) continue;
        const z = wa * a.window[2] + wb * b.window[2] + wc * c.window[2];
        const color = a.color.map((_, k) => wa * a.color[k] + wb * b.color[k] + wc * c.color[k]);
        frags.push({ x, y, z, color, bary: [wa, wb, wc], fan: i - 1 });
        break;
      }
    }
  }
  return { bbox: frags.length ? [bx0, by0, bx1, by1] : null, edges, frags };
}

// ---------------------------------------------------------------- PNG
const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
const crc32 = (buf) => {
  let c = 0xffffffff;
  for (const b of buf) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
};
function pngChunk(type, data) {
  const len = Buffer.alloc(4);
  len.writeUInt32BE(data.length);
  const td = Buffer.concat([Buffer.from(type, 'latin1'), data]);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(td));
  return Buffer.concat([len, td, crc]);
}
// rgba: Uint8Array of W*H*4 in GL order (row 0 = bottom); the PNG's top row is the window's top.
function pngDataUri(rgba) {
  const raw = Buffer.alloc((W * 4 + 1) * H);
  for (let row = 0; row < H; row++) {
    const y = H - 1 - row;
    raw[row * (W * 4 + 1)] = 0; // filter: none
    Buffer.from(rgba.buffer, rgba.byteOffset + y * W * 4, W * 4).copy(raw, row * (W * 4 + 1) + 1);
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(W, 0);
  ihdr.writeUInt32BE(H, 4);
  ihdr[8] = 8; // bit depth
  ihdr[9] = 6; // RGBA
  const png = Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    pngChunk('IHDR', ihdr),
    pngChunk('IDAT', deflateSync(raw)),
    pngChunk('IEND', Buffer.alloc(0)),
  ]);
  return 'data:image/png;base64,' + png.toString('base64');
}
const imageOf = (fn) => {
  const img = new Uint8Array(W * H * 4);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) img.set(fn(x, y), (y * W + x) * 4);
  return img;
};

// ---------------------------------------------------------------- run the pipeline
function render() {
  const color = new Uint8Array(W * H * 4);
  for (let i = 0; i < W * H; i++) color.set(CLEAR, i * 4);
  const depth = new Float64Array(W * H).fill(1);
  const lastPrim = new Int32Array(W * H).fill(-1);
  const overdraw = new Int32Array(W * H);
  const removed = new Uint8Array(W * H);
  const fragmentsAt = new Map(); // pixel index -> history entries
  const frames = [];
  const outDraws = [];
  const outlines = []; // window-space outlines of the drawn primitives (wireframe image)
  let primId = 0;

  draws.forEach((draw, drawId) => {
    const verts = draw.vertices.map((v, i) => transformVertex(draw, v, i));
    const primitives = [];
    for (let first = 0; first + 2 < verts.length; first += 3) {
      const tri = [verts[first], verts[first + 1], verts[first + 2]];
      const win = tri.map((v) => toWindow(v.clip));
      const fx = win.map((w) => w.fixed);
      const signedArea = ((fx[1][0] - fx[0][0]) * (fx[2][1] - fx[0][1]) - (fx[2][0] - fx[0][0]) * (fx[1][1] - fx[0][1])) / 2 / 65536;
      const facing = signedArea > 0 ? 'front' : 'back';
      const culled = facing === 'back';
      const prim = {
        id: primId,
        kind: 'triangle',
        vertices: tri.map((v, k) => {
          const out = {
            index: v.index, object: fv(v.object), eye: fv(v.eye), eye_normal: fv(v.eye_normal),
            clip: fv(v.clip), ndc: fv(win[k].ndc), window: fv(win[k].window), window_fixed: win[k].fixed,
            color: fv(v.color),
          };
          if (v.lighting) out.lighting = v.lighting;
          return out;
        }),
        provoking: 2,
        signed_area: f(signedArea),
        facing,
        culled,
        cull_reason: culled ? 'GL_BACK culled: signed area < 0 with GL_CCW front faces' : '',
        clipping: { planes: [], output_vertices: 3, new_vertices: [] },
        raster: { bbox: null, edges: [], fragments: 0 },
      };
      if (!culled) {
        const clipped = clipPolygon(tri.map((v, k) => ({ clip: v.clip, color: v.color, id: k })));
        prim.clipping = {
          planes: clipped.planes,
          output_vertices: clipped.poly.length,
          new_vertices: clipped.created.map((v) => ({ t: f(v.t), from: v.from, to: v.to, clip: fv(v.clip), window: fv(toWindow(v.clip).window) })),
        };
        const winPts = clipped.poly.map((v) => {
          const w = toWindow(v.clip);
          return { fixed: w.fixed, window: w.window, color: v.color };
        });
        outlines.push(winPts.map((p) => p.window));
        const ras = rasterizePolygon(winPts);
        prim.raster = { bbox: ras.bbox, edges: ras.edges, fragments: ras.frags.length };
        for (const fr of ras.frags) {
          const pi = fr.y * W + fr.x;
          const buffer = depth[pi];
          const pass = fr.z < buffer;
          const before = Array.from(color.subarray(pi * 4, pi * 4 + 4));
          const fragColor8 = fr.color.map(to8);
          if (pass) {
            color.set(fragColor8, pi * 4);
            depth[pi] = fr.z;
            lastPrim[pi] = primId;
          } else {
            removed[pi] = 1;
          }
          overdraw[pi]++;
          const after = Array.from(color.subarray(pi * 4, pi * 4 + 4));
          if (!fragmentsAt.has(pi)) fragmentsAt.set(pi, []);
          fragmentsAt.get(pi).push({
            draw: drawId, primitive: primId, depth: f(fr.z),
            tests: {
              scissor: true,
              alpha: { enabled: false, pass: true },
              stencil: { enabled: false, pass: true },
              depth: { enabled: true, func: 'GL_LESS', fragment: f(fr.z), buffer: f(buffer), mask: true, pass },
            },
            color_before: before, color_after: after, written: pass,
            fragment: {
              color: fv(fr.color), texcoord: [[0, 0, 0, 1]], texels: [], texenv: [], fog: null,
              blend: { enabled: false }, logic_op: { enabled: false },
              interpolation: { fan_triangle: fr.fan, barycentric: fv(fr.bary) },
            },
          });
        }
      }
      primitives.push(prim);
      frames.push({ primitive: primId, image: pngDataUri(color) });
      primId++;
    }
    outDraws.push({ id: drawId, call: draw.call, mode: draw.mode, vertex_count: draw.vertices.length, primitives });
  });

  // Stage images of the end state.
  const palette = [[230, 80, 70], [90, 200, 110], [80, 140, 240], [240, 190, 60], [190, 110, 230]];
  const maxOver = Math.max(1, ...overdraw);
  const wire = new Uint8Array(W * H * 4);
  for (let i = 0; i < W * H; i++) wire.set([0, 0, 0, 255], i * 4);
  for (const poly of outlines) {
    for (let i = 0; i < poly.length; i++) {
      const a = poly[i], b = poly[(i + 1) % poly.length];
      const steps = Math.ceil(Math.max(Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1])) * 2) + 1;
      for (let s = 0; s <= steps; s++) {
        const x = Math.floor(a[0] + ((b[0] - a[0]) * s) / steps), y = Math.floor(a[1] + ((b[1] - a[1]) * s) / steps);
        if (x >= 0 && x < W && y >= 0 && y < H) wire.set([255, 255, 255, 255], (y * W + x) * 4);
      }
    }
  }
  const stageImages = {
    color: pngDataUri(color),
    depth: pngDataUri(imageOf((x, y) => { const g = Math.round(depth[y * W + x] * 255); return [g, g, g, 255]; })),
    primitive_id: pngDataUri(imageOf((x, y) => { const p = lastPrim[y * W + x]; return p < 0 ? [0, 0, 0, 255] : [...palette[p % palette.length], 255]; })),
    overdraw: pngDataUri(imageOf((x, y) => { const o = overdraw[y * W + x] / maxOver; return [Math.round(255 * o), Math.round(120 * o), Math.round(40 * (1 - o)), 255]; })),
    wireframe: pngDataUri(wire),
    removed: pngDataUri(imageOf((x, y) => (removed[y * W + x] ? [255, 60, 60, 255] : [0, 0, 0, 255]))),
  };
  const stageCaptions = {
    color: 'final colour buffer',
    depth: 'depth buffer: black = near (0), white = far (1)',
    primitive_id: 'which primitive wrote each pixel last (black: none)',
    overdraw: 'fragments per pixel, dark = 0, bright = ' + maxOver,
    wireframe: 'outlines of the primitives as rasterized (after clipping)',
    removed: 'pixels where at least one fragment was rejected by a per-fragment test',
  };
  return { color, fragmentsAt, frames, draws: outDraws, stageImages, stageCaptions };
}

// Traced pixels: one with three fragments (one rejected by the depth test) and one with two.
function pickTraced(fragmentsAt) {
  let three = null, two = null;
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const h = fragmentsAt.get(y * W + x) || [];
      if (!three && h.length === 3 && h.some((e) => !e.written)) three = [x, y];
      if (!two && h.length === 2 && h[0].primitive === 0) two = [x, y];
    }
  }
  if (!three || !two) throw new Error('the scene has no pixel with the wanted histories');
  return [three, two];
}

function buildTrace({ limit }) {
  const r = render();
  const traced = pickTraced(r.fragmentsAt);
  const total = r.frames.length;
  const capped = total > limit;
  const draws = r.draws
    .map((d) => ({ ...d, primitives: d.primitives.filter((p) => p.id < limit) }))
    .filter((d) => d.primitives.length > 0);
  const pixels = traced.map(([x, y]) => {
    const pi = y * W + x;
    const history = (r.fragmentsAt.get(pi) || []).filter((e) => e.primitive < limit).slice(0, limit);
    return { x, y, final: Array.from(r.color.subarray(pi * 4, pi * 4 + 4)), history };
  });
  let frames = r.frames.filter((fr) => fr.primitive < limit);
  if (capped) frames = frames.filter((fr) => fr.primitive % 2 === 0);
  return {
    format: 'fixpipe-trace',
    version: 1,
    framebuffer: { width: W, height: H },
    capped,
    cap_note: capped ? `limit=${limit}: primitives after #${limit - 1} were drawn but not recorded` : '',
    limit,
    step: null,
    traced_pixels: traced,
    draws,
    pixels,
    frames,
    stage_images: r.stageImages,
    stage_captions: r.stageCaptions,
    // A key the viewer does not know: it must show up in the generic view.
    generator: { program: 'tests/trace_browser/make_fixture.mjs', note: 'hand-made fixture, not fixpipe output' },
  };
}

const outDir = process.argv[2] || path.dirname(fileURLToPath(import.meta.url));
writeFileSync(path.join(outDir, 'fixture_trace.json'), JSON.stringify(buildTrace({ limit: 1000 }), null, 1) + '\n');
writeFileSync(path.join(outDir, 'fixture_trace_capped.json'), JSON.stringify(buildTrace({ limit: 3 }), null, 1) + '\n');
console.log('wrote fixture_trace.json and fixture_trace_capped.json in ' + outDir);
