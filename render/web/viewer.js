// foresight view: the page's script (render/web/viewer.js, inlined by `foresight view`).
//
// It reads the one JSON object in #foresight-data (render/src/view_page.cpp
// writes it: large arrays are little-endian typed arrays in base64, the grid
// is run-length encoded), draws the map on a canvas with the colours, edge
// styles, layers and legend words of `foresight render` (data.style), and
// answers clicks, the time slider and the scripting surface window.foresight
// (docs/viewer.md). It makes no network request.
(function () {
  'use strict';

  // Marks for the readiness benchmark (scripts/bench-viewer.sh reads them).
  const mark = (name) => { if (performance.mark) performance.mark('foresight-' + name); };
  mark('script');
  const data = JSON.parse(document.getElementById('foresight-data').textContent);
  mark('parsed');

  // ------------------------------------------------------------ decoding

  function bytesOf(b64) {
    const text = atob(b64);
    const out = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) out[i] = text.charCodeAt(i);
    return out;
  }
  const u8 = (b) => bytesOf(b);
  const u16 = (b) => { const a = bytesOf(b); return new Uint16Array(a.buffer, 0, a.length >> 1); };
  const u32 = (b) => { const a = bytesOf(b); return new Uint32Array(a.buffer, 0, a.length >> 2); };
  const i32 = (b) => { const a = bytesOf(b); return new Int32Array(a.buffer, 0, a.length >> 2); };
  const f32 = (b) => { const a = bytesOf(b); return new Float32Array(a.buffer, 0, a.length >> 2); };
  const f64 = (b) => { const a = bytesOf(b); return new Float64Array(a.buffer, 0, a.length >> 3); };
  function idLists(j) { return { offsets: u32(j.offsets), ids: j.width === 2 ? u16(j.ids) : u32(j.ids) }; }
  function listOf(lists, k) { return lists.ids.subarray(lists.offsets[k], lists.offsets[k + 1]); }
  function rings(j) { return { offsets: u32(j.offsets), xy: f32(j.xy) }; }
  // 16-bit steps of quantum_m from an origin, back to metres.
  function quantizedRings(j) {
    const q = u16(j.xy_u16), xy = new Float32Array(q.length);
    for (let i = 0; i < q.length; i += 2) {
      xy[i] = j.origin_x_m + q[i] * j.quantum_m;
      xy[i + 1] = j.origin_y_m + q[i + 1] * j.quantum_m;
    }
    return { offsets: u32(j.offsets), xy };
  }
  // What only a selection needs is decoded on the first selection, so the page is ready sooner.
  function lazy(make) { let value = null; return () => (value === null ? (value = make()) : value); }

  const style = data.style;
  const colors = style.colors;
  const grid = data.map;
  const N = data.nodes.count;
  const E = data.edges.count;
  const nodeXY = f32(data.nodes.xy);
  const nodeKind = u8(data.nodes.kind);  // 0 corridor, 1 junction, 2 room, 3 destination
  const islandRank = data.nodes.island_rank ? u32(data.nodes.island_rank) : null;
  const names = new Map(data.nodes.names.map((o) => [o.node, o.name]));
  const edgeU = u32(data.edges.u);
  const edgeV = u32(data.edges.v);
  const edgeClass = u8(data.edges.class);
  const edgeRobot = u8(data.edges.robot_passable);
  const edgeLength = f64(data.edges.length_m);
  const pathOffsets = u32(data.edges.path_offsets);
  const pathXY = f32(data.edges.path_xy);
  const visibility = lazy(() => idLists(data.visibility));
  const fov = lazy(() => idLists(data.fov));
  const polygons = lazy(() => quantizedRings(data.polygons));
  const outline = rings(grid.outline);
  const KIND_COLOR = [colors.corridor, colors.junction, colors.room, colors.destination];

  // Per node: its edges (adjacency) and the FOV entries leaving it, ascending
  // by entry (2e: u -> v, 2e + 1: v -> u), the JSON export's order.
  const adjOffsets = new Uint32Array(N + 1);
  for (let e = 0; e < E; e++) { adjOffsets[edgeU[e] + 1]++; if (edgeV[e] !== edgeU[e]) adjOffsets[edgeV[e] + 1]++; }
  for (let k = 0; k < N; k++) adjOffsets[k + 1] += adjOffsets[k];
  const adjEdge = new Uint32Array(adjOffsets[N]);
  {
    const fill = adjOffsets.slice(0, N);
    for (let e = 0; e < E; e++) {
      adjEdge[fill[edgeU[e]]++] = e;
      if (edgeV[e] !== edgeU[e]) adjEdge[fill[edgeV[e]]++] = e;
    }
  }
  const fovFrom = lazy(() => {
    const count = Math.min(fov().offsets.length - 1, 2 * E);
    const offsets = new Uint32Array(N + 1);
    for (let i = 0; i < count; i++) offsets[(i % 2 === 0 ? edgeU[i >> 1] : edgeV[i >> 1]) + 1]++;
    for (let k = 0; k < N; k++) offsets[k + 1] += offsets[k];
    const entries = new Uint32Array(offsets[N]);
    const fill = offsets.slice(0, N);
    for (let i = 0; i < count; i++) entries[fill[i % 2 === 0 ? edgeU[i >> 1] : edgeV[i >> 1]]++] = i;
    return { offsets, entries };
  });
  function fovEntriesOf(k) { const f = fovFrom(); return f.entries.subarray(f.offsets[k], f.offsets[k + 1]); }
  function otherEnd(e, k) { return edgeU[e] === k ? edgeV[e] : edgeU[e]; }

  // ------------------------------------------------------------ episode and policy

  const ep = data.episode ? decodeEpisode(data.episode) : null;
  function decodeEpisode(j) {
    const b = j.beliefs;
    return {
      kind: j.kind, title: j.title, beliefLabel: j.belief_label, goalLabel: j.goal_label, start: j.start,
      count: j.count, modes: j.modes, actions: j.actions,
      t: f32(j.t), robot: f32(j.robot), person: f32(j.person), flags: u8(j.flags), mode: u8(j.mode),
      action: u8(j.action), robotNode: i32(j.robot_node), goal: i32(j.goal), belief: i32(j.belief),
      beliefCount: b.count, beliefSteps: i32(b.steps), beliefWeights: f32(b.weights),
      particlesStep: j.particles.step, particles: f32(j.particles.xy), events: j.events,
    };
  }
  function beliefAt(i) {
    const b = ep ? ep.belief[i] : -1;
    return b < 0 ? null : ep.beliefWeights.subarray(b * N, (b + 1) * N);
  }
  const policy = data.policy ? {
    name: data.policy.name, variant: data.policy.variant, moves: idLists(data.policy.moves),
    tables: data.policy.tables.map((t) => ({ start: t.start, learned: u8(t.learned), rule: u8(t.rule) })),
  } : null;

  // ------------------------------------------------------------ routes

  // The robot's shortest route, read off the distances to its end as the
  // runtime does (runtime/src/core/graph_route.cpp): distances by Dijkstra over
  // robot-passable edges, summed in double and rounded to float once; from each
  // node the neighbour v with length + d(v) == d(node) within 1 mm + 1e-6 of the
  // distance, the smallest id first (the shorter edge on a tie).
  const routeCache = new Map();
  function distancesTo(to) {
    if (routeCache.has(to)) return routeCache.get(to);
    const dist = new Float64Array(N).fill(Infinity);
    const heap = [];  // [distance, node], a binary heap
    const push = (d, v) => {
      heap.push([d, v]);
      let i = heap.length - 1;
      while (i > 0) { const p = (i - 1) >> 1; if (heap[p][0] <= heap[i][0]) break; [heap[p], heap[i]] = [heap[i], heap[p]]; i = p; }
    };
    const pop = () => {
      const top = heap[0], last = heap.pop();
      if (heap.length > 0) {
        heap[0] = last;
        let i = 0;
        for (;;) {
          const l = 2 * i + 1, r = l + 1;
          let m = i;
          if (l < heap.length && heap[l][0] < heap[m][0]) m = l;
          if (r < heap.length && heap[r][0] < heap[m][0]) m = r;
          if (m === i) break;
          [heap[m], heap[i]] = [heap[i], heap[m]];
          i = m;
        }
      }
      return top;
    };
    dist[to] = 0;
    push(0, to);
    while (heap.length > 0) {
      const [d, k] = pop();
      if (d > dist[k]) continue;
      for (let a = adjOffsets[k]; a < adjOffsets[k + 1]; a++) {
        const e = adjEdge[a];
        if (!edgeRobot[e]) continue;
        const v = otherEnd(e, k);
        const nd = d + edgeLength[e];
        if (nd < dist[v]) { dist[v] = nd; push(nd, v); }
      }
    }
    const rounded = new Float32Array(dist);  // float, as the compiled tables
    if (routeCache.size > 16) routeCache.clear();
    routeCache.set(to, rounded);
    return rounded;
  }
  function walk(d, from, to, visited) {
    const nodes = [from], edges = [];
    if (visited) visited[from] = 1;
    let cur = from;
    while (cur !== to) {
      if (nodes.length >= N) return null;
      const here = d[cur], tol = 1e-3 + 1e-6 * here;
      let next = -1, nextEdge = -1;
      for (let a = adjOffsets[cur]; a < adjOffsets[cur + 1]; a++) {
        const e = adjEdge[a];
        if (!edgeRobot[e]) continue;
        const v = otherEnd(e, cur), there = d[v];
        if (visited ? visited[v] : !(there < here)) continue;
        if (!(Math.abs(edgeLength[e] + there - here) <= tol)) continue;
        if (next < 0 || v < next || (v === next && edgeLength[e] < edgeLength[nextEdge])) { next = v; nextEdge = e; }
      }
      if (next < 0) return null;
      nodes.push(next);
      edges.push(nextEdge);
      if (visited) visited[next] = 1;
      cur = next;
    }
    return { nodes, edges };
  }
  function robotRoute(from, to) {
    if (from === to) return { nodes: [from], edges: [], length_m: 0 };
    const d = distancesTo(to);
    if (!isFinite(d[from])) return null;
    const r = walk(d, from, to, null) || walk(d, from, to, new Uint8Array(N));
    if (!r) return null;
    r.length_m = r.edges.reduce((s, e) => s + edgeLength[e], 0);
    return r;
  }

  // ------------------------------------------------------------ the canvas

  mark('decoded');
  const canvas = document.getElementById('map');
  const ctx = canvas.getContext('2d');
  // A big grid is first drawn from a coarse image (one pixel per f x f cells,
  // walls first), and at full resolution once the page is ready.
  const coarseFactor = Math.max(1, Math.ceil(Math.max(grid.width_cells, grid.height_cells) / 1024));
  let gridCanvas = makeGridImage(coarseFactor);
  mark('grid');
  const view = { s: 1, cx: 0, cy: 0, w: 1, h: 1 };  // px per m, the world point in the middle, CSS size
  const state = {
    selected: -1, fovEntry: 0, routeTo: -1, route: null, step: 0, playing: false, showParticles: false,
    policyTable: 0, layers: Object.fromEntries(style.layers.map((l) => [l, true])), hover: -1,
  };

  function makeGridImage(f) {
    const W = grid.width_cells, H = grid.height_cells;
    if (W <= 0 || H <= 0) return null;
    const cw = Math.ceil(W / f), ch = Math.ceil(H / f);
    const c = document.createElement('canvas');
    c.width = cw;
    c.height = ch;
    const g = c.getContext('2d');
    const img = g.createImageData(cw, ch);
    const px = new Uint32Array(img.data.buffer);
    const abgr = (hex) => {
      const v = parseInt(hex.slice(1), 16);
      return (0xff000000 | ((v & 0xff) << 16) | (v & 0xff00) | ((v >> 16) & 0xff)) >>> 0;
    };
    const palette = [abgr(colors.free), abgr(colors.occupied), abgr(colors.unknown)];
    const values = u8(grid.grid.values), lengths = u16(grid.grid.lengths);
    // Coarse pixels show the most telling cell under them: occupied, then unknown, then free.
    const rank = [1, 3, 2];
    const shown = f > 1 ? new Uint8Array(cw * ch) : null;
    let idx = 0;
    const total = W * H;
    for (let r = 0; r < values.length && idx < total; r++) {
      const state = palette[values[r]] !== undefined ? values[r] : 2;
      let len = Math.min(lengths[r], total - idx);
      while (len > 0) {  // rows bottom-up in the grid, top-down on the canvas
        const row = Math.floor(idx / W), col = idx - row * W, take = Math.min(len, W - col);
        if (!shown) {
          const at = (H - 1 - row) * W + col;
          px.fill(palette[state], at, at + take);
        } else {
          const base = (ch - 1 - Math.floor(row / f)) * cw;
          for (let x = Math.floor(col / f), x1 = Math.floor((col + take - 1) / f); x <= x1; x++) {
            if (rank[state] > shown[base + x]) { shown[base + x] = rank[state]; px[base + x] = palette[state]; }
          }
        }
        idx += take;
        len -= take;
      }
    }
    g.putImageData(img, 0, 0);
    return c;
  }

  const widthM = grid.width_cells * grid.resolution_m, heightM = grid.height_cells * grid.resolution_m;
  // nav2's origin yaw turns the grid about its origin corner; the page shows the world frame, north up.
  const yaw = grid.origin_yaw_rad || 0;
  const box = (() => {
    const c = Math.cos(yaw), s = Math.sin(yaw);
    const xs = [], ys = [];
    for (const [u, v] of [[0, 0], [widthM, 0], [0, heightM], [widthM, heightM]]) {
      xs.push(grid.origin_x_m + c * u - s * v);
      ys.push(grid.origin_y_m + s * u + c * v);
    }
    const x0 = Math.min(...xs), y0 = Math.min(...ys);
    return {x0, y0, w: Math.max(...xs) - x0, h: Math.max(...ys) - y0};
  })();
  function fit() {
    const pad = 0.95;
    view.s = Math.max(1e-3, Math.min(view.w / Math.max(box.w, 1e-6), view.h / Math.max(box.h, 1e-6)) * pad);
    view.cx = box.x0 + box.w / 2;
    view.cy = box.y0 + box.h / 2;
  }
  const sx = (x) => (x - view.cx) * view.s + view.w / 2;
  const sy = (y) => view.h / 2 - (y - view.cy) * view.s;
  const wx = (px) => (px - view.w / 2) / view.s + view.cx;
  const wy = (py) => view.cy - (py - view.h / 2) / view.s;
  // Dots, rings and lines grow a little with the scale, as in the picture (RenderGeometry::mark()).
  const markSize = () => Math.min(1.6, Math.max(0.8, view.s / 40));

  function resize() {
    const r = canvas.getBoundingClientRect();
    const first = view.w === 1 && view.h === 1;
    view.w = Math.max(1, r.width);
    view.h = Math.max(1, r.height);
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(view.w * dpr);
    canvas.height = Math.round(view.h * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (first) fit();
    requestDraw();
  }

  let drawPending = false;
  function requestDraw() {
    if (drawPending) return;
    drawPending = true;
    requestAnimationFrame(() => { drawPending = false; draw(); });
  }

  function circle(x, y, r) { ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); }
  function ring(x, y, r, width, color) { circle(x, y, r); ctx.lineWidth = width; ctx.strokeStyle = color; ctx.stroke(); }
  function diamond(x, y, r) {
    ctx.beginPath(); ctx.moveTo(x, y - r); ctx.lineTo(x + r, y); ctx.lineTo(x, y + r); ctx.lineTo(x - r, y); ctx.closePath();
  }
  function scaleColor(f) {
    const stops = style.scale;
    const v = isFinite(f) ? Math.min(1, Math.max(0, f)) : 0;
    const pos = v * (stops.length - 1), i = Math.min(stops.length - 2, Math.floor(pos)), t = pos - i;
    const a = parseInt(stops[i].slice(1), 16), b = parseInt(stops[i + 1].slice(1), 16);
    const ch = (s) => Math.round(((a >> s) & 255) + (((b >> s) & 255) - ((a >> s) & 255)) * t);
    return 'rgb(' + ch(16) + ',' + ch(8) + ',' + ch(0) + ')';
  }
  function nodeColor(k) {
    if (islandRank && islandRank[k] > 0) return style.islands[(islandRank[k] - 1) % style.islands.length];
    return KIND_COLOR[nodeKind[k]] || colors.corridor;
  }
  function inView(x, y, margin) { return x > -margin && y > -margin && x < view.w + margin && y < view.h + margin; }
  function polyPath(xy, from, to, close) {
    ctx.moveTo(sx(xy[2 * from]), sy(xy[2 * from + 1]));
    for (let p = from + 1; p < to; p++) ctx.lineTo(sx(xy[2 * p]), sy(xy[2 * p + 1]));
    if (close) ctx.closePath();
  }
  function edgePath(e) { polyPath(pathXY, pathOffsets[e], pathOffsets[e + 1], false); }

  function draw() {
    const m = markSize();
    ctx.fillStyle = colors.white;
    ctx.fillRect(0, 0, view.w, view.h);
    const L = state.layers;
    const belief = ep ? beliefAt(state.step) : null;
    if (L.grid && gridCanvas) {
      ctx.imageSmoothingEnabled = false;
      if (yaw === 0) {
        ctx.drawImage(gridCanvas, sx(grid.origin_x_m), sy(grid.origin_y_m + heightM), widthM * view.s, heightM * view.s);
      } else {
        ctx.save();  // about the origin corner; the canvas's y points down, so the turn is -yaw
        ctx.translate(sx(grid.origin_x_m), sy(grid.origin_y_m));
        ctx.rotate(-yaw);
        ctx.drawImage(gridCanvas, 0, -heightM * view.s, widthM * view.s, heightM * view.s);
        ctx.restore();
      }
    }
    const k = state.selected;
    if (L.visibility && k >= 0) drawVisibility(k, m);
    if (L.outline && outline.offsets.length > 1) {
      ctx.beginPath();
      for (let r = 0; r + 1 < outline.offsets.length; r++) {
        if (outline.offsets[r + 1] - outline.offsets[r] >= 2) polyPath(outline.xy, outline.offsets[r], outline.offsets[r + 1], true);
      }
      ctx.globalAlpha = 0.9; ctx.strokeStyle = colors.outline; ctx.lineWidth = 1.5; ctx.lineJoin = 'round'; ctx.stroke();
      ctx.globalAlpha = 1;
    }
    if (L.edges) drawEdges(m, k >= 0 ? 0.7 : ep ? 0.55 : 1.0);
    if (L.route) drawRoutes(m);
    const policyShown = policy && k >= 0 && L.values;
    if (ep && L.values && !policyShown) drawEpisodeValues(m, belief);
    if (L.nodes) drawNodes(m, k, ep && L.values && !policyShown && (belief || state.showParticles));
    if (policyShown) drawPolicy(m, k);
    if (ep) drawEpisodeAgents(m);
    if (k >= 0 && L.nodes) drawFocus(k, m);
    if (L.labels) drawLabels(m, k);
    updateScaleBar();
  }

  function drawVisibility(k, m) {
    const poly = polygons();
    if (k + 1 < poly.offsets.length && poly.offsets[k + 1] - poly.offsets[k] >= 3) {
      ctx.beginPath();
      polyPath(poly.xy, poly.offsets[k], poly.offsets[k + 1], true);
      ctx.globalAlpha = 0.45; ctx.fillStyle = colors.visibility_fill; ctx.fill();
      ctx.globalAlpha = 1; ctx.strokeStyle = colors.visibility_line; ctx.lineWidth = 1.2; ctx.stroke();
    }
    const x = sx(nodeXY[2 * k]), y = sy(nodeXY[2 * k + 1]);
    ctx.setLineDash([6, 4]);
    ring(x, y, grid.robot.range_m * view.s, 1.4, colors.visible_ring);
    ctx.setLineDash([]);
    const entries = fovEntriesOf(k);
    entries.forEach((i, n) => {
      if (state.fovEntry !== -1 && state.fovEntry !== n) return;
      const heading = fovHeading(i);
      const half = grid.robot.fov_deg * Math.PI / 360, r = grid.robot.range_m * view.s;
      ctx.beginPath();
      ctx.moveTo(x, y);
      ctx.arc(x, y, r, -heading - half, -heading + half);
      ctx.closePath();
      ctx.globalAlpha = 0.18; ctx.fillStyle = colors.fov; ctx.fill();
      ctx.globalAlpha = 1; ctx.strokeStyle = colors.fov; ctx.lineWidth = 1.4 * m; ctx.stroke();
    });
  }
  // Along the first piece of the directed edge's path, as the FOV set was computed (fov_sets.hpp).
  function fovHeading(i) {
    const e = i >> 1, fromU = i % 2 === 0, a = pathOffsets[e], b = pathOffsets[e + 1];
    const k = fromU ? edgeU[e] : edgeV[e];
    let px, py;
    if (b - a >= 2) {
      const p = fromU ? a + 1 : b - 2;
      px = pathXY[2 * p]; py = pathXY[2 * p + 1];
    } else {
      const o = fromU ? edgeV[e] : edgeU[e];
      px = nodeXY[2 * o]; py = nodeXY[2 * o + 1];
    }
    return Math.atan2(py - nodeXY[2 * k + 1], px - nodeXY[2 * k]);
  }

  function drawEdges(m, alpha) {
    ctx.lineCap = 'round';
    style.edges.forEach((s, c) => {
      ctx.beginPath();
      for (let e = 0; e < E; e++) if (edgeClass[e] === c) edgePath(e);
      ctx.setLineDash(s.dotted ? [0.01, s.gap * m] : s.dash > 0 ? [s.dash * m, s.gap * m] : []);
      ctx.lineWidth = s.width * m;
      ctx.strokeStyle = s.color;
      ctx.globalAlpha = s.fades ? alpha : 1;
      ctx.stroke();
    });
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }

  function strokeNodePath(nodes, edges, color, width, dash) {
    ctx.beginPath();
    for (let i = 0; i < edges.length; i++) {
      const e = edges[i], a = pathOffsets[e], b = pathOffsets[e + 1];
      const forward = edgeU[e] === nodes[i];
      for (let p = 0; p < b - a; p++) {
        const q = forward ? a + p : b - 1 - p;
        const x = sx(pathXY[2 * q]), y = sy(pathXY[2 * q + 1]);
        if (i === 0 && p === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      }
    }
    ctx.setLineDash(dash); ctx.strokeStyle = color; ctx.lineWidth = width; ctx.lineCap = 'round'; ctx.stroke();
    ctx.setLineDash([]);
  }

  function drawRoutes(m) {
    if (state.route) strokeNodePath(state.route.nodes, state.route.edges, colors.route, 3 * m, [8, 5]);
    if (!ep) return;
    // The robot's path and the person's walk so far.
    const upto = state.step;
    ctx.beginPath();
    for (let i = 0; i <= upto; i++) {
      const x = sx(ep.person[2 * i]), y = sy(ep.person[2 * i + 1]);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.globalAlpha = 0.55; ctx.strokeStyle = colors.person; ctx.lineWidth = 2.4 * m; ctx.stroke();
    ctx.beginPath();
    for (let i = 0; i <= upto; i++) {
      const x = sx(ep.robot[3 * i]), y = sy(ep.robot[3 * i + 1]);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.globalAlpha = 0.8; ctx.strokeStyle = colors.route; ctx.lineWidth = 2.2 * m; ctx.setLineDash([8, 5]); ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }

  function drawEpisodeValues(m, belief) {
    if (state.showParticles) {
      const shown = ep.particlesStep >= 0 && ep.particles.length > 0;
      if (!shown) return;
      ctx.fillStyle = colors.value_edge;
      ctx.globalAlpha = 0.6;
      for (let p = 0; p < ep.particles.length; p += 2) {
        ctx.fillRect(sx(ep.particles[p]) - 1.5, sy(ep.particles[p + 1]) - 1.5, 3, 3);
      }
      ctx.globalAlpha = 1;
      return;
    }
    if (!belief) return;
    let top = 0;
    for (let n = 0; n < N; n++) if (belief[n] > top) top = belief[n];
    const order = Array.from({ length: N }, (_, i) => i).sort((a, b) => belief[a] - belief[b]);  // larger on top
    for (const n of order) {
      const x = sx(nodeXY[2 * n]), y = sy(nodeXY[2 * n + 1]);
      if (!inView(x, y, 20)) continue;
      if (nodeKind[n] === 3) diamond(x, y, 7 * m); else circle(x, y, 4.6 * m);
      ctx.fillStyle = scaleColor(top > 0 ? belief[n] / top : 0); ctx.fill();
      ctx.strokeStyle = colors.value_edge; ctx.lineWidth = 0.9; ctx.stroke();
    }
  }

  function drawNodes(m, k, valuesShown) {
    const vis = k >= 0 ? new Set(listOf(visibility(), k)) : null;
    if (valuesShown) return;  // the value dots stand for the nodes, as in the picture
    for (let n = 0; n < N; n++) {
      const x = sx(nodeXY[2 * n]), y = sy(nodeXY[2 * n + 1]);
      if (!inView(x, y, 20)) continue;
      ctx.globalAlpha = vis && n !== k && !vis.has(n) ? 0.3 : 1;
      if (nodeKind[n] === 3) {
        diamond(x, y, style.destination_radius * m);
        ctx.fillStyle = nodeColor(n); ctx.fill();
        ctx.strokeStyle = colors.white; ctx.lineWidth = 1.5; ctx.stroke();
      } else {
        circle(x, y, style.node_dot_radius * m);
        ctx.fillStyle = nodeColor(n); ctx.fill();
        ctx.strokeStyle = colors.white; ctx.lineWidth = 0.8; ctx.stroke();
      }
    }
    ctx.globalAlpha = 1;
  }

  function drawFocus(k, m) {
    for (const n of listOf(visibility(), k)) ring(sx(nodeXY[2 * n]), sy(nodeXY[2 * n + 1]), 5.6 * m, 2.0 * m, colors.visible_ring);
    const entries = fovEntriesOf(k);
    entries.forEach((i, n) => {
      if (state.fovEntry !== -1 && state.fovEntry !== n) return;
      for (const f of listOf(fov(), i)) ring(sx(nodeXY[2 * f]), sy(nodeXY[2 * f + 1]), 9 * m, 2.2 * m, colors.fov);
    });
    const x = sx(nodeXY[2 * k]), y = sy(nodeXY[2 * k + 1]);
    circle(x, y, 9 * m); ctx.fillStyle = colors.white; ctx.fill();
    ctx.strokeStyle = colors.focus; ctx.lineWidth = 3 * m; ctx.stroke();
    circle(x, y, 3.5 * m); ctx.fillStyle = colors.fov; ctx.fill();
    if (state.routeTo >= 0) {
      const tx = sx(nodeXY[2 * state.routeTo]), ty = sy(nodeXY[2 * state.routeTo + 1]);
      ring(tx, ty, 10 * m, 2.6, colors.white); ring(tx, ty, 10 * m, 1.6, colors.route); ring(tx, ty, 14 * m, 1.6, colors.route);
    }
  }

  function text(t, x, y, size, bold, color, halo) {
    ctx.font = (bold ? 'bold ' : '') + size + 'px sans-serif';
    if (halo) { ctx.lineWidth = halo; ctx.strokeStyle = 'rgba(255,255,255,0.9)'; ctx.lineJoin = 'round'; ctx.strokeText(t, x, y); }
    ctx.fillStyle = color;
    ctx.fillText(t, x, y);
  }
  function drawLabels(m, k) {
    if (view.s >= 25) {
      for (let n = 0; n < N; n++) {
        if (nodeKind[n] === 3 || n === k) continue;
        const x = sx(nodeXY[2 * n]), y = sy(nodeXY[2 * n + 1]);
        if (!inView(x, y, 0)) continue;
        text(String(n), x + 3.5 * m, y - 3.5 * m, 9.5, false, colors.id_text, 2.5);
      }
    }
    for (const [n, name] of names) {
      const x = sx(nodeXY[2 * n]), y = sy(nodeXY[2 * n + 1]);
      if (!inView(x, y, 200)) continue;
      text(name + ' (' + n + ')', x + 7 * m, y - 8 * m, 13, true, colors.text, 3.5);
    }
    if (k >= 0) text('K=' + k, sx(nodeXY[2 * k]) + 10 * m, sy(nodeXY[2 * k + 1]) + 16 * m, 12, true, colors.focus, 3.5);
  }

  function drawEpisodeAgents(m) {
    const i = state.step;
    const rx = sx(ep.robot[3 * i]), ry = sy(ep.robot[3 * i + 1]), heading = ep.robot[3 * i + 2];
    const rotating = (ep.flags[i] & 2) !== 0;
    const range = grid.robot.range_m * view.s, half = grid.robot.fov_deg * Math.PI / 360;
    ctx.beginPath();
    if (rotating) ctx.arc(rx, ry, range, 0, 2 * Math.PI);
    else { ctx.moveTo(rx, ry); ctx.arc(rx, ry, range, -heading - half, -heading + half); ctx.closePath(); }
    ctx.globalAlpha = 0.12; ctx.fillStyle = colors.robot; ctx.fill();
    ctx.globalAlpha = 0.7; ctx.strokeStyle = colors.robot; ctx.lineWidth = 1.2; ctx.stroke();
    ctx.globalAlpha = 1;
    for (const ev of ep.events) {
      if (ev.step > i) break;
      const x = sx(ev.x), y = sy(ev.y), r = 5 * m;
      if (ev.kind === 'lost') {
        for (const [c, w] of [[colors.white, 4.6], [colors.lost, 2.4]]) {
          ctx.beginPath(); ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r); ctx.moveTo(x - r, y + r); ctx.lineTo(x + r, y - r);
          ctx.strokeStyle = c; ctx.lineWidth = w; ctx.lineCap = 'round'; ctx.stroke();
        }
      } else if (ev.kind === 'seen') {
        ring(x, y, 5.5 * m, 4.6, colors.white); ring(x, y, 5.5 * m, 2.6, colors.seen_again);
      } else if (ev.kind === 'handoff') {
        diamond(x, y, 6 * m); ctx.lineWidth = 2.4; ctx.strokeStyle = colors.subtitle; ctx.stroke();
      } else if (ev.kind === 'found') {
        ring(x, y, 8 * m, 3, colors.seen_again);
      }
    }
    const g = ep.goal[i];
    if (g >= 0) {
      const x = sx(nodeXY[2 * g]), y = sy(nodeXY[2 * g + 1]), r = 10 * m;
      ring(x, y, r, 2.6, colors.white); ring(x, y, r, 1.6, colors.goal); ring(x, y, r + 4, 1.6, colors.goal);
    }
    const believed = believedNode(i);
    if (believed >= 0) {
      const x = sx(nodeXY[2 * believed]), y = sy(nodeXY[2 * believed + 1]);
      ctx.setLineDash([3, 3]); ring(x, y, 7 * m, 2.4, colors.person); ctx.setLineDash([]);
    }
    const px = sx(ep.person[2 * i]), py = sy(ep.person[2 * i + 1]);
    const pr = Math.max(5, 0.2 * view.s);
    circle(px, py, pr); ctx.fillStyle = colors.person; ctx.fill(); ctx.strokeStyle = colors.white; ctx.lineWidth = 1.5; ctx.stroke();
    circle(px, py, pr * 0.35); ctx.fillStyle = colors.white; ctx.fill();
    const rr = Math.max(6, grid.robot.radius_m * view.s);
    circle(rx, ry, rr); ctx.fillStyle = colors.robot; ctx.fill(); ctx.strokeStyle = colors.white; ctx.lineWidth = 1.5; ctx.stroke();
    ctx.beginPath(); ctx.moveTo(rx, ry); ctx.lineTo(rx + 1.9 * rr * Math.cos(heading), ry - 1.9 * rr * Math.sin(heading));
    ctx.strokeStyle = colors.robot; ctx.lineWidth = 2.5; ctx.stroke();
  }
  // The believed person: the heaviest node of the belief shown at step i.
  function believedNode(i) {
    const b = beliefAt(i);
    if (!b) return -1;
    let best = -1, top = 0;
    for (let n = 0; n < N; n++) if (b[n] > top) { top = b[n]; best = n; }
    return best;
  }

  // The policy at robot node r: every node p coloured by the action picked
  // with the person predicted there; a black ring where it overrides the rule.
  function actionColor(code) {
    const a = style.actions;
    return code === 0 ? a.wait : code === 1 ? a.observe : a.moves[(code - 2) % a.moves.length];
  }
  function actionName(r, code) {
    if (code === 0) return 'wait';
    if (code === 1) return 'observe (360\u00b0)';
    const moves = listOf(policy.moves, r);
    return code - 2 < moves.length ? 'move to ' + moves[code - 2] : 'action ' + code;
  }
  function drawPolicy(m, r) {
    const t = policy.tables[state.policyTable];
    if (!t) return;
    const moves = listOf(policy.moves, r);
    const x0 = sx(nodeXY[2 * r]), y0 = sy(nodeXY[2 * r + 1]);
    moves.forEach((v, j) => {
      const x1 = sx(nodeXY[2 * v]), y1 = sy(nodeXY[2 * v + 1]);
      ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
      ctx.strokeStyle = actionColor(2 + j); ctx.lineWidth = 5 * m; ctx.lineCap = 'round'; ctx.stroke();
    });
    for (let p = 0; p < N; p++) {
      const x = sx(nodeXY[2 * p]), y = sy(nodeXY[2 * p + 1]);
      if (!inView(x, y, 20)) continue;
      const code = t.learned[r * N + p];
      if (code !== t.rule[r * N + p]) ring(x, y, 7 * m, 2.4, colors.focus);
      circle(x, y, 4.6 * m); ctx.fillStyle = actionColor(code); ctx.fill();
    }
  }

  // ------------------------------------------------------------ scale bar

  function updateScaleBar() {
    const target = 120 / view.s;  // metres in about 120 px
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    const len = [1, 2, 5, 10].map((f) => f * p).filter((v) => v <= target).pop() || p;
    document.getElementById('scale-bar').style.width = (len * view.s) + 'px';
    document.getElementById('scale-label').textContent = (len >= 1 ? len : len.toPrecision(1)) + ' m';
  }

  // ------------------------------------------------------------ panel

  const el = (id) => document.getElementById(id);
  function element(tag, props, children) {
    const e = document.createElement(tag);
    Object.assign(e, props || {});
    for (const c of children || []) e.append(c);
    return e;
  }
  const KIND_NAMES = ['corridor', 'junction', 'room', 'destination'];

  function showSelection() {
    const k = state.selected;
    const box = el('selection'), choice = el('fov-choice'), routeInfo = el('route-info');
    choice.replaceChildren();
    routeInfo.replaceChildren();
    if (k < 0) { box.textContent = 'No node selected.'; showPolicyInfo(); return; }
    const o = listOf(visibility(), k);
    box.replaceChildren(
      element('div', { textContent: 'node ' + k + ' (' + KIND_NAMES[nodeKind[k]] + (names.has(k) ? ', ' + names.get(k) : '') +
        ') at (' + nodeXY[2 * k].toFixed(2) + ', ' + nodeXY[2 * k + 1].toFixed(2) + ') m' }),
      element('div', { textContent: style.wording.visible_ring + ': ' + o.length + ' nodes' }));
    const entries = fovEntriesOf(k);
    if (entries.length > 0) {
      const radio = (value, label) => {
        const input = element('input', { type: 'radio', name: 'fov', checked: state.fovEntry === value });
        input.addEventListener('change', () => { state.fovEntry = value; requestDraw(); });
        return element('label', {}, [input, ' ' + label]);
      };
      choice.append(element('div', { className: 'muted', textContent: 'FOV sets (' + style.wording.fov_cone + '), by edge:' }));
      entries.forEach((i, n) => {
        choice.append(radio(n, 'toward ' + otherEnd(i >> 1, k) + ' (edge ' + (i >> 1) + '): ' + listOf(fov(), i).length + ' nodes'));
      });
      choice.append(radio(-1, 'all of them'));
    }
    if (state.routeTo >= 0) {
      routeInfo.textContent = state.route
        ? 'robot route ' + k + ' \u2192 ' + state.routeTo + ': ' + state.route.length_m.toFixed(2) + ' m, ' + state.route.nodes.length + ' nodes'
        : 'no robot route from ' + k + ' to ' + state.routeTo + ' (robot-impassable)';
    }
    showPolicyInfo();
  }

  function showPolicyInfo() {
    if (!policy) return;
    const info = el('policy-info');
    const t = policy.tables[state.policyTable];
    const r = state.selected;
    if (!t || r < 0) { info.textContent = 'Select a node: the robot standing there.'; return; }
    const counts = new Map();
    let overrides = 0;
    for (let p = 0; p < N; p++) {
      const code = t.learned[r * N + p];
      counts.set(code, (counts.get(code) || 0) + 1);
      if (code !== t.rule[r * N + p]) overrides++;
    }
    const rows = [...counts.entries()].sort((a, b) => a[0] - b[0]).map(([code, n]) => element('tr', {}, [
      element('td', {}, [element('span', { className: 'swatch', style: 'background:' + actionColor(code) })]),
      element('td', { textContent: actionName(r, code) }),
      element('td', { textContent: n + ' predicted nodes' })]));
    const parts = [
      element('div', { textContent: 'robot at node ' + r + ', person out of view and predicted at each node (its colour):' }),
      element('table', { className: 'actions' }, rows),
      element('div', { className: overrides ? 'override' : 'muted',
        textContent: 'overrides the rule at ' + overrides + ' of ' + N + ' predicted nodes (black rings)' })];
    if (ep && ep.robotNode[state.step] === r && ep.goal[state.step] >= 0 && ep.kind === 'follow') {
      const s = r * N + ep.goal[state.step];
      parts.push(element('div', { textContent: 'at this step (predicted node ' + ep.goal[state.step] + '): learned ' +
        actionName(r, t.learned[s]) + ', rule ' + actionName(r, t.rule[s]) }));
    }
    info.replaceChildren(...parts);
  }

  function showStep() {
    if (!ep) return;
    const i = state.step;
    el('slider').value = String(i);
    const b = beliefAt(i);
    const mode = ep.modes[ep.mode[i]] || '';
    const action = ep.actions[ep.action[i]] || '';
    const lines = [
      'step ' + i + ' of ' + (ep.count - 1) + ', t = ' + ep.t[i].toFixed(1) + ' s' + (mode ? ', ' + mode : ''),
      'person ' + ((ep.flags[i] & 1) ? 'in view' : 'out of view') + ((ep.flags[i] & 2) ? ', robot rotating (360\u00b0)' : '') +
        (action ? '; decision: ' + action : ''),
    ];
    if (ep.goal[i] >= 0) lines.push(ep.goalLabel + ': node ' + ep.goal[i]);
    lines.push(b ? ep.beliefLabel + (ep.beliefSteps[ep.belief[i]] !== i ? ' (recorded at step ' + ep.beliefSteps[ep.belief[i]] + ')' : '') +
      '; believed person at node ' + believedNode(i) : 'no belief recorded at this step');
    if (state.showParticles) {
      lines.push(ep.particlesStep >= 0 ? ep.particles.length / 2 + ' particles, recorded at step ' + ep.particlesStep : 'no particles recorded');
    }
    el('step-info').replaceChildren(...lines.map((l) => element('div', { textContent: l })));
    const items = el('events').children;
    for (let n = 0; n < items.length; n++) items[n].classList.toggle('current', Number(items[n].dataset.step) <= i &&
      (n + 1 >= items.length || Number(items[n + 1].dataset.step) > i));
    showPolicyInfo();
  }

  function drawTicks() {
    const c = el('ticks'), w = c.getBoundingClientRect().width || 300, dpr = window.devicePixelRatio || 1;
    c.width = Math.round(w * dpr);
    c.height = Math.round(14 * dpr);
    const g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, 14);
    const color = { seen: colors.seen_again, lost: colors.lost, handoff: colors.subtitle, found: colors.seen_again, decision: colors.frame };
    for (const ev of ep.events) {
      const x = ep.count > 1 ? ev.step / (ep.count - 1) * (w - 1) : 0;
      g.fillStyle = color[ev.kind] || colors.frame;
      g.fillRect(Math.round(x), ev.kind === 'decision' ? 8 : 0, ev.kind === 'decision' ? 1 : 2, ev.kind === 'decision' ? 6 : 14);
    }
  }

  function setupEpisode() {
    el('episode-panel').hidden = false;
    el('episode-title').textContent = ep.title;
    const slider = el('slider');
    slider.max = String(ep.count - 1);
    slider.addEventListener('input', () => { setStep(Number(slider.value)); });
    el('play').addEventListener('click', () => { state.playing ? stop() : play(); });
    el('show-particles').addEventListener('change', (e) => { state.showParticles = e.target.checked; showStep(); requestDraw(); });
    const list = el('events');
    for (const ev of ep.events) {
      if (ev.kind === 'decision' && ep.events.length > 400) continue;  // long runs: the slider's ticks show them
      const li = element('li', { textContent: 't = ' + ep.t[ev.step].toFixed(1) + ' s: ' + ev.kind + (ev.label ? ' \u2014 ' + ev.label : '') });
      li.dataset.step = String(ev.step);
      li.addEventListener('click', () => setStep(ev.step));
      list.append(li);
    }
    drawTicks();
  }
  let timer = null;
  function play() {
    state.playing = true;
    el('play').textContent = 'Pause';
    if (state.step >= ep.count - 1) setStep(0);
    let last = performance.now(), acc = 0;
    const dt = ep.count > 1 ? Math.max(0.05, (ep.t[ep.count - 1] - ep.t[0]) / (ep.count - 1)) : 1;
    const tick = (now) => {
      if (!state.playing) return;
      acc += (now - last) / 1000 * Number(el('speed').value);
      last = now;
      if (acc >= dt) {
        const n = Math.floor(acc / dt);
        acc -= n * dt;
        setStep(Math.min(ep.count - 1, state.step + n));
        if (state.step >= ep.count - 1) { stop(); return; }
      }
      timer = requestAnimationFrame(tick);
    };
    timer = requestAnimationFrame(tick);
  }
  function stop() {
    state.playing = false;
    if (timer !== null) cancelAnimationFrame(timer);
    timer = null;
    el('play').textContent = 'Play';
  }
  function setStep(i) {
    state.step = i;
    showStep();
    requestDraw();
  }

  function setupPolicy() {
    el('policy-panel').hidden = false;
    el('policy-title').textContent = policy.name + ' (variant ' + policy.variant + ')';
    const select = el('policy-start');
    policy.tables.forEach((t, n) => select.append(element('option', { value: String(n), textContent: t.start })));
    const fromEpisode = ep ? policy.tables.findIndex((t) => t.start === ep.start) : -1;
    state.policyTable = fromEpisode >= 0 ? fromEpisode : 0;
    select.value = String(state.policyTable);
    select.addEventListener('change', () => { state.policyTable = Number(select.value); showPolicyInfo(); requestDraw(); });
  }

  function setupLayers() {
    const box = el('layers');
    for (const l of style.layers) {
      const input = element('input', { type: 'checkbox', checked: true });
      input.addEventListener('change', () => { state.layers[l] = input.checked; requestDraw(); });
      box.append(element('label', {}, [input, ' ' + l]));
    }
  }

  // The legend: the picture's items for this map (style.legend), then the
  // overlays' in the picture's words (style.wording).
  function swatch(name) {
    const c = element('canvas', { width: 30, height: 14 });
    const g = c.getContext('2d');
    const line = (color, width, dash) => { g.setLineDash(dash || []); g.beginPath(); g.moveTo(3, 7); g.lineTo(27, 7); g.strokeStyle = color; g.lineWidth = width; g.lineCap = 'round'; g.stroke(); };
    const box = (color) => { g.fillStyle = color; g.fillRect(0.5, 0.5, 29, 13); g.strokeStyle = '#808080'; g.strokeRect(0.5, 0.5, 29, 13); };
    const dot = (color, r) => { g.beginPath(); g.arc(15, 7, r, 0, 2 * Math.PI); g.fillStyle = color; g.fill(); };
    const edge = (cls) => { const s = style.edges[cls]; line(s.color, s.width, s.dotted ? [0.01, s.gap] : s.dash > 0 ? [s.dash, s.gap] : []); };
    switch (name) {
      case 'free': box(colors.free); break;
      case 'occupied': box(colors.occupied); break;
      case 'unknown': box(colors.unknown); break;
      case 'outline': line(colors.outline, 1.4); break;
      case 'impassable_edge': edge(0); break;
      case 'robot_edge': edge(1); break;
      case 'human_only_edge': edge(2); break;
      case 'shape_blocked_edge': edge(3); break;
      case 'corridor': dot(colors.corridor, 4); break;
      case 'junction': dot(colors.junction, 4); break;
      case 'room': dot(colors.room, 4); break;
      case 'island': for (let i = 0; i < 3; i++) { g.beginPath(); g.arc(7 + 8 * i, 7, 3.4, 0, 2 * Math.PI); g.fillStyle = style.islands[i]; g.fill(); } break;
      case 'destination': g.beginPath(); g.moveTo(15, 0); g.lineTo(22, 7); g.lineTo(15, 14); g.lineTo(8, 7); g.closePath(); g.fillStyle = colors.destination; g.fill(); break;
      case 'visibility': g.globalAlpha = 0.45; box(colors.visibility_fill); g.globalAlpha = 1; break;
      case 'visible_ring': g.beginPath(); g.arc(15, 7, 5.5, 0, 2 * Math.PI); g.strokeStyle = colors.visible_ring; g.lineWidth = 2.2; g.stroke(); break;
      case 'fov_ring': g.beginPath(); g.arc(15, 7, 6, 0, 2 * Math.PI); g.strokeStyle = colors.fov; g.lineWidth = 2.2; g.stroke(); break;
      case 'fov_cone': g.beginPath(); g.moveTo(2, 7); g.lineTo(28, 0); g.lineTo(28, 14); g.closePath(); g.globalAlpha = 0.25; g.fillStyle = colors.fov; g.fill(); g.globalAlpha = 1; g.strokeStyle = colors.fov; g.stroke(); break;
      case 'focus_node': g.beginPath(); g.arc(15, 7, 5.5, 0, 2 * Math.PI); g.fillStyle = colors.white; g.fill(); g.strokeStyle = colors.focus; g.lineWidth = 2.4; g.stroke(); dot(colors.fov, 2.2); break;
      case 'gradient': for (let i = 0; i < 30; i++) { g.fillStyle = scaleColor((i + 0.5) / 30); g.fillRect(i, 0, 1.2, 14); } break;
      case 'robot': dot(colors.robot, 5); break;
      case 'person': dot(colors.person, 5); break;
      case 'person_path': line(colors.person, 2.4); break;
      case 'goal': g.beginPath(); g.arc(15, 7, 3.5, 0, 2 * Math.PI); g.strokeStyle = colors.goal; g.lineWidth = 1.6; g.stroke(); g.beginPath(); g.arc(15, 7, 6.5, 0, 2 * Math.PI); g.stroke(); break;
      case 'route': line(colors.route, 3, [8, 5]); break;
      case 'lost_at': g.beginPath(); g.moveTo(10, 2); g.lineTo(20, 12); g.moveTo(10, 12); g.lineTo(20, 2); g.strokeStyle = colors.lost; g.lineWidth = 2.4; g.stroke(); break;
      case 'seen_again_at': g.beginPath(); g.arc(15, 7, 5, 0, 2 * Math.PI); g.strokeStyle = colors.seen_again; g.lineWidth = 2.6; g.stroke(); break;
      default: box(colors.no_value);
    }
    return c;
  }
  function legendItem(name, label) { return element('li', {}, [swatch(name), element('span', { textContent: label })]); }
  function setupLegend() {
    const list = el('legend');
    for (const it of style.legend) list.append(legendItem(it.swatch, it.label));
    const w = style.wording;
    for (const s of ['focus_node', 'visibility', 'visible_ring', 'fov_cone', 'fov_ring']) list.append(legendItem(s, w[s] + ' (a selected node K)'));
    list.append(legendItem('route', 'robot route between two clicked nodes'));
    if (ep) {
      list.append(legendItem('gradient', ep.beliefLabel));
      list.append(legendItem('robot', w.robot));
      list.append(legendItem('person', 'person (true position)'));
      list.append(legendItem('person_path', w.person_path));
      list.append(legendItem('lost_at', w.lost_at));
      list.append(legendItem('seen_again_at', w.seen_again_at));
      list.append(legendItem('goal', ep.goalLabel || w.goal));
    }
  }

  // ------------------------------------------------------------ selection and input

  function checkNode(k, what) {
    if (!Number.isInteger(k) || k < 0 || k >= N) throw new RangeError(what + ': ' + k + ' is not a node (0..' + (N - 1) + ')');
  }
  function selectNode(k) {
    state.selected = k;
    state.fovEntry = 0;
    state.routeTo = -1;
    state.route = null;
    showSelection();
    requestDraw();
  }
  function routeTo(k) {
    state.routeTo = k;
    state.route = robotRoute(state.selected, k);
    showSelection();
    requestDraw();
  }
  // First click: a node's view; second click on another node: the route to it; then a new selection.
  function clickNode(k) {
    if (k < 0) { selectNode(-1); return; }
    if (state.selected >= 0 && state.routeTo < 0 && k !== state.selected) routeTo(k);
    else if (k === state.selected && state.routeTo < 0) selectNode(-1);
    else selectNode(k);
  }
  function nodeAt(px, py, radius) {
    let best = -1, bestD = radius * radius;
    for (let n = 0; n < N; n++) {
      const dx = sx(nodeXY[2 * n]) - px, dy = sy(nodeXY[2 * n + 1]) - py, d = dx * dx + dy * dy;
      if (d <= bestD) { bestD = d; best = n; }
    }
    return best;
  }

  const pointers = new Map();
  let gesture = null;
  function local(e) { const r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; }
  function zoomAt(px, py, factor) {
    const x = wx(px), y = wy(py);
    view.s = Math.min(5000, Math.max(1e-3, view.s * factor));
    view.cx = x - (px - view.w / 2) / view.s;
    view.cy = y + (py - view.h / 2) / view.s;
    requestDraw();
  }
  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, local(e));
    const pts = [...pointers.values()];
    gesture = pts.length === 1
      ? { kind: 'pan', start: pts[0], moved: false, cx: view.cx, cy: view.cy }
      : { kind: 'pinch', d: Math.hypot(pts[0][0] - pts[1][0], pts[0][1] - pts[1][1]), s: view.s, moved: true };
  });
  canvas.addEventListener('pointermove', (e) => {
    const p = local(e);
    if (!pointers.has(e.pointerId)) { showHover(p); return; }
    pointers.set(e.pointerId, p);
    if (!gesture) return;
    if (gesture.kind === 'pan') {
      const dx = p[0] - gesture.start[0], dy = p[1] - gesture.start[1];
      if (Math.hypot(dx, dy) > 4) gesture.moved = true;
      if (gesture.moved) {
        canvas.classList.add('dragging');
        view.cx = gesture.cx - dx / view.s;
        view.cy = gesture.cy + dy / view.s;
        requestDraw();
      }
    } else if (pointers.size >= 2) {
      const pts = [...pointers.values()];
      const d = Math.hypot(pts[0][0] - pts[1][0], pts[0][1] - pts[1][1]);
      const mx = (pts[0][0] + pts[1][0]) / 2, my = (pts[0][1] + pts[1][1]) / 2;
      if (gesture.d > 0) zoomAt(mx, my, (gesture.s * d / gesture.d) / view.s);
    }
  });
  function endPointer(e) {
    const p = local(e);
    pointers.delete(e.pointerId);
    canvas.classList.remove('dragging');
    if (gesture && gesture.kind === 'pan' && !gesture.moved && e.type === 'pointerup') clickNode(nodeAt(p[0], p[1], 12));
    gesture = pointers.size === 1 ? { kind: 'pan', start: [...pointers.values()][0], moved: true, cx: view.cx, cy: view.cy } : null;
  }
  canvas.addEventListener('pointerup', endPointer);
  canvas.addEventListener('pointercancel', endPointer);
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const p = local(e);
    zoomAt(p[0], p[1], Math.exp(-e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015)));
  }, { passive: false });
  canvas.addEventListener('dblclick', () => { fit(); requestDraw(); });
  function showHover(p) {
    const k = nodeAt(p[0], p[1], 10), box = el('hover');
    if (k < 0) { box.hidden = true; return; }
    box.hidden = false;
    box.textContent = 'node ' + k + (names.has(k) ? ' ' + names.get(k) : '') + ' \u00b7 ' + KIND_NAMES[nodeKind[k]];
    box.style.left = (p[0] + 12) + 'px';
    box.style.top = (p[1] + 12) + 'px';
  }
  window.addEventListener('keydown', (e) => {
    if (!ep || e.target.tagName === 'SELECT') return;
    if (e.key === 'ArrowRight') setStep(Math.min(ep.count - 1, state.step + 1));
    else if (e.key === 'ArrowLeft') setStep(Math.max(0, state.step - 1));
    else if (e.key === ' ' && e.target.tagName !== 'BUTTON') { e.preventDefault(); state.playing ? stop() : play(); }
  });
  window.addEventListener('resize', resize);

  // ------------------------------------------------------------ start

  el('title').textContent = grid.name;
  el('summary').textContent = N + ' nodes, ' + E + ' edges; ' + grid.width_cells + ' \u00d7 ' + grid.height_cells +
    ' cells at ' + grid.resolution_m + ' m; robot FOV ' + grid.robot.fov_deg + '\u00b0, range ' + grid.robot.range_m + ' m';
  setupLayers();
  setupLegend();
  if (ep) setupEpisode();
  if (policy) setupPolicy();
  resize();
  showSelection();
  if (ep) showStep();
  draw();
  mark('drawn');

  // ------------------------------------------------------------ scripting surface

  window.foresight = Object.freeze({
    version: data.version,
    // {nodes, edges, steps, map}: steps is 0 without an episode.
    info() { return { nodes: N, edges: E, steps: ep ? ep.count : 0, map: grid.name }; },
    // Node k's visibility set O_k and its FOV sets (one per FOV entry leaving k,
    // in the JSON export's order); also selects k on the map.
    select(k) {
      checkNode(k, 'select');
      selectNode(k);
      draw();
      return { visible: Array.from(listOf(visibility(), k)), fov: Array.from(fovEntriesOf(k), (i) => Array.from(listOf(fov(), i))) };
    },
    // The robot's shortest route a -> b over robot-passable edges ({nodes, edges, length_m}), or null; drawn from a.
    route(a, b) {
      checkNode(a, 'route');
      checkNode(b, 'route');
      selectNode(a);
      if (a !== b) routeTo(b);
      draw();
      const r = robotRoute(a, b);
      return r ? { nodes: r.nodes.slice(), edges: r.edges.slice(), length_m: r.length_m } : null;
    },
    // Shows step i of the episode: {step, time_s, belief_sum (null where none is recorded), robot, person}.
    setStep(i) {
      if (!ep) throw new RangeError('setStep: the page has no episode');
      if (!Number.isInteger(i) || i < 0 || i >= ep.count) throw new RangeError('setStep: ' + i + ' is not a step (0..' + (ep.count - 1) + ')');
      setStep(i);
      draw();
      const b = beliefAt(i);
      let sum = null;
      if (b) { sum = 0; for (let n = 0; n < N; n++) sum += b[n]; }
      return {
        step: i, time_s: ep.t[i], belief_sum: sum,
        robot: { x: ep.robot[3 * i], y: ep.robot[3 * i + 1], heading: ep.robot[3 * i + 2], node: ep.robotNode[i] },
        person: { x: ep.person[2 * i], y: ep.person[2 * i + 1], visible: (ep.flags[i] & 1) !== 0, believed_node: believedNode(i) },
      };
    },
    // Milliseconds from the start of navigation to the page being ready (performance.now()).
    ready_ms: performance.now(),
  });
  document.body.dataset.ready = 'true';
  el('status').textContent = 'ready in ' + Math.round(window.foresight.ready_ms) + ' ms';
  if (coarseFactor > 1) {
    setTimeout(() => { gridCanvas = makeGridImage(1); mark('full-grid'); requestDraw(); }, 0);
  }
})();
