// The review page of aeroform runs (docs/manual.md, "Review pages"): the frame at the cursor,
// telemetry plots (uPlot) on the same cursor, events, the summary and the resolved scene. The
// data is the JSON that render/review/page.cc inlines; this script needs nothing else.
(function () {
  "use strict";

  const data = JSON.parse(document.getElementById("aeroform-data").textContent);
  const runs = data.runs;
  const RUN_COLORS = ["#4fc3f7", "#ffb74d", "#81c784", "#ce93d8", "#ef5350", "#e6e9ef"];
  const DASHES = [[], [6, 3], [2, 3], [10, 3, 2, 3]];
  const EVENT_COLORS = { start: "#4fc3f7", tangency: "#26a69a", entry: "#ef5350", violation: "#ef5350",
                         replan: "#ffb74d", closest: "#e6e9ef" };
  const SPAN_COLORS = { saturated: "rgba(255,183,77,0.10)", unrealisable: "rgba(154,163,181,0.10)",
                        zone_violated: "rgba(239,83,80,0.18)" };
  const errors = [];
  window.addEventListener("error", (e) => errors.push(String(e.message)));

  // ---- data: base64 typed arrays, decoded when first used
  function decode(text, Type) {
    const bin = atob(text);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }
  function withGaps(values) {  // uPlot draws null as a gap; NaN would break its scales
    const out = new Array(values.length);
    for (let i = 0; i < values.length; ++i) out[i] = Number.isNaN(values[i]) ? null : values[i];
    return out;
  }
  for (const run of runs) {
    run.cursorT = decode(run.cursor.t_s, Float64Array);
    run.displayT = Array.from(decode(run.display.t_s, Float64Array));
    run.columnNames = Object.keys(run.display.columns || {});
    run.cache = { cursor: {}, display: {} };
    run.cursorColumn = (name) => run.cache.cursor[name] ||
      (run.cache.cursor[name] = run.cursor.columns[name] ? decode(run.cursor.columns[name], Float64Array) : null);
    run.displayColumn = (name) => run.cache.display[name] ||
      (run.cache.display[name] = run.display.columns[name] ? withGaps(decode(run.display.columns[name], Float32Array)) : null);
    run.missing = new Set(run.frames.missing);
    run.endT = run.cursorT[run.cursorT.length - 1];
  }

  // ---- the timeline: every cursor time of every run, so that each run's every frame is a stop
  const stops = (() => {
    const all = [];
    for (const run of runs) for (const t of run.cursorT) all.push(t);
    all.sort((a, b) => a - b);
    const out = [];
    for (const t of all) if (!out.length || t > out[out.length - 1] + 1e-9) out.push(t);
    return out;
  })();
  const endT = stops[stops.length - 1];
  function lastAtOrBefore(times, t) {  // binary search; 0 before the first
    let lo = 0, hi = times.length - 1;
    if (t <= times[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function frameFile(i) { return "frames/frame_" + String(i).padStart(6, "0") + ".png"; }
  function frameUrl(run, i) { return (run.dir === "." ? "" : run.dir + "/") + frameFile(i); }
  function fmt(v, digits) {
    if (v === null || v === undefined || Number.isNaN(v)) return "—";
    if (Number.isInteger(v) && Math.abs(v) < 1e15) return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential((digits || 4) - 1) : v.toPrecision(digits || 4);
  }

  const state = { index: 0, t_s: 0, playing: false, speed: 1, shown: [], plots: [] };

  // ---- header
  const first = runs[0];
  document.getElementById("title").textContent = runs.map((r) => r.name).join(" · ");
  document.getElementById("subtitle").textContent = runs.length > 1
    ? runs.length + " runs on one time cursor, colours: " + runs.map((r, k) => r.name + " " + ["blue", "orange", "green", "violet", "red", "white"][k % 6]).join(", ")
    : (first.summary.scene ? first.summary.scene.kind + " " : "") + "· " + first.summary.status +
      " · " + first.frames.count + " frames · " + fmt(first.endT, 6) + " s";

  // ---- frames, side by side
  const framesBox = document.getElementById("frames");
  const figures = runs.map((run, k) => {
    const fig = document.createElement("figure");
    if (!run.frames.count) {
      fig.innerHTML = "<figcaption><b></b> · no frames (run with --no-render): plots only</figcaption>";
      fig.querySelector("b").textContent = run.name;
      framesBox.appendChild(fig);
      return { fig, img: null };
    }
    const box = document.createElement("div");
    box.className = "frame-box";
    box.style.aspectRatio = run.frames.width_px + " / " + run.frames.height_px;
    // the plots stay in view below: at most 56 % of the window's height, side by side when several
    box.style.maxWidth = "calc(56vh * " + (run.frames.width_px / run.frames.height_px).toFixed(4) + ")";
    const img = document.createElement("img");
    img.alt = run.name + " frame";
    img.dataset.run = String(k);
    const missing = document.createElement("div");
    missing.className = "missing";
    box.append(img, missing);
    const cap = document.createElement("figcaption");
    fig.append(box, cap);
    if (runs.length > 1) fig.style.borderColor = RUN_COLORS[k % RUN_COLORS.length];
    img.addEventListener("error", () => {
      fig.classList.add("is-missing");
      missing.textContent = "frame " + img.dataset.frame + " is missing (" + frameFile(Number(img.dataset.frame)) + ")";
      const shown = state.shown[k];
      if (shown && shown.src === img.getAttribute("src")) shown.missing = true;
    });
    img.addEventListener("load", () => {
      const shown = state.shown[k];
      if (shown && shown.src === img.getAttribute("src")) shown.loaded = true;
    });
    framesBox.appendChild(fig);
    return { fig, img, cap, missing };
  });
  if (runs.every((r) => !r.frames.count)) framesBox.style.display = "none";

  const preload = new Map();  // url → Image, the frames around the cursor
  function warm(run, i) {
    for (let d = -3; d <= 12; ++d) {
      const j = i + (state.playing ? d : Math.round(d * 0.6));
      if (j < 0 || j >= run.frames.count || run.missing.has(j)) continue;
      const url = frameUrl(run, j);
      if (preload.has(url)) { const im = preload.get(url); preload.delete(url); preload.set(url, im); continue; }
      const im = new Image();
      im.src = url;
      preload.set(url, im);
    }
    while (preload.size > 48 * runs.length) preload.delete(preload.keys().next().value);
  }

  function showFrames() {
    runs.forEach((run, k) => {
      const f = figures[k];
      if (!run.frames.count) { state.shown[k] = null; return; }
      const i = Math.min(lastAtOrBefore(run.cursorT, state.t_s), run.frames.count - 1);
      const src = frameUrl(run, i);
      const t = run.cursorT[i];
      f.cap.innerHTML = "<b></b> · frame " + i + " / " + run.frames.count + " · t = " + fmt(t, 7) + " s";
      f.cap.querySelector("b").textContent = run.name;
      if (f.img.getAttribute("src") !== src) {
        f.fig.classList.toggle("is-missing", run.missing.has(i));
        f.missing.textContent = "frame " + i + " is missing (" + frameFile(i) + ")";
        state.shown[k] = { frame: i, t_s: t, src, loaded: false, missing: run.missing.has(i) };
        f.img.dataset.frame = String(i);
        if (!run.missing.has(i)) f.img.setAttribute("src", src);
        else f.img.removeAttribute("src");
      }
      warm(run, i);
    });
  }

  // ---- the slider, its marks, the readouts
  const slider = document.getElementById("slider");
  slider.max = String(stops.length - 1);
  const marks = document.getElementById("marks");
  const pct = (t) => (endT > 0 ? (100 * t / endT) : 0) + "%";
  // the first run's spans on the slider; every run's in the plots
  for (const [kind, spans] of Object.entries(first.spans)) {
    for (const [a, b] of spans) {
      const s = document.createElement("div");
      s.className = "span span-" + kind;
      s.style.left = pct(a);
      s.style.width = "max(1px, calc(" + pct(b) + " - " + pct(a) + "))";
      s.title = kind.replace("_", " ") + " " + fmt(a, 6) + "–" + fmt(b, 6) + " s";
      marks.appendChild(s);
    }
  }
  runs.forEach((run, k) => {
    for (const e of run.events) {
      const tick = document.createElement("div");
      tick.className = "tick kind-" + e.kind;
      tick.style.left = pct(e.t_s);
      tick.title = (runs.length > 1 ? run.name + ": " : "") + e.label + " at " + fmt(e.t_s, 7) + " s";
      tick.addEventListener("click", () => setTime(e.t_s));
      marks.appendChild(tick);
    }
  });
  const timeText = document.getElementById("time"), frameText = document.getElementById("frame-number");
  function showReadouts() {
    const orbits = first.period_s > 0 ? state.t_s / first.period_s : NaN;
    timeText.textContent = "t = " + fmt(state.t_s, 7) + " s = " + (Number.isNaN(orbits) ? "—" : orbits.toFixed(3)) + " orbits";
    frameText.textContent = runs.length === 1 && first.frames.count
      ? "frame " + state.index + " of " + first.frames.count
      : "stop " + state.index + " of " + stops.length;
  }

  // ---- plots: uPlot, one per chart of the first run's strip, every run overlaid
  const plotsBox = document.getElementById("plots");
  let hovered = null;  // the plot under the mouse drives the cursor
  function spanAndEventHook(u) {
    const ctx = u.ctx, top = u.bbox.top, height = u.bbox.height;
    ctx.save();
    runs.forEach((run, k) => {
      for (const [kind, spans] of Object.entries(run.spans)) {
        ctx.fillStyle = SPAN_COLORS[kind];
        for (const [a, b] of spans) {
          const x0 = u.valToPos(a, "x", true), x1 = Math.max(u.valToPos(b, "x", true), x0 + 1);
          ctx.fillRect(x0, top, x1 - x0, height);
        }
      }
      ctx.setLineDash([4, 3]);
      ctx.lineWidth = 1;
      for (const e of run.events) {
        const x = u.valToPos(e.t_s, "x", true);
        ctx.strokeStyle = EVENT_COLORS[e.kind] || "#fff";
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, top + height);
        ctx.stroke();
      }
    });
    ctx.restore();
  }

  // y ticks: uPlot's fixed decimals print the thrust's 1e-4 m/s² as 0; such values in exponent form
  function tickLabels(u, splits) {
    const largest = Math.max(...splits.map((v) => Math.abs(v)));
    if (largest !== 0 && (largest < 1e-2 || largest >= 1e6)) return splits.map((v) => (v === 0 ? "0" : v.toExponential(1)));
    return splits.map((v) => String(Number(v.toPrecision(12))));
  }

  // as the dashboard draws them: commands dashed, demands dotted
  function dashOf(column) {
    return /_cmd(_|$)/.test(column) ? [6, 3] : /_dem(_|$)/.test(column) ? [2, 3] : [];
  }

  function makePlot(spec, removable) {
    const box = document.createElement("div");
    box.className = "plot";
    const head = document.createElement("div");
    head.className = "plot-head";
    const title = document.createElement("span");
    title.className = "plot-title";
    title.textContent = spec.title;
    const values = document.createElement("span");
    values.className = "values";
    head.append(title, values);
    if (removable) {
      const x = document.createElement("button");
      x.className = "remove";
      x.type = "button";
      x.title = "remove this plot";
      x.textContent = "×";
      head.appendChild(x);
      x.addEventListener("click", () => {
        plot.u.destroy();
        box.remove();
        state.plots.splice(state.plots.indexOf(plot), 1);
      });
    }
    box.appendChild(head);
    const holder = document.createElement("div");
    box.appendChild(holder);
    plotsBox.appendChild(box);

    const tables = [], series = [{ label: "t [s]", value: (u, v) => fmt(v, 7) }];
    runs.forEach((run, k) => {
      const columns = spec.columns.filter((c) => run.displayColumn(c));
      if (!columns.length) return;
      tables.push([run.displayT, ...columns.map((c) => run.displayColumn(c))]);
      columns.forEach((c, j) => {
        series.push({
          label: runs.length > 1 ? c + " · " + run.name : c,
          stroke: runs.length > 1 ? RUN_COLORS[k % RUN_COLORS.length] : RUN_COLORS[j % RUN_COLORS.length],
          dash: runs.length > 1 ? DASHES[j % DASHES.length] : dashOf(c),
          width: 1.5, spanGaps: false, points: { show: false },
          value: (u, v) => fmt(v, 5),
        });
      });
    });
    const joined = tables.length === 1 ? tables[0] : uPlot.join(tables);
    const opts = {
      width: Math.max(300, plotsBox.clientWidth - 18), height: 190,
      scales: { x: { time: false } },
      series,
      axes: [
        { stroke: "#9aa3b5", grid: { stroke: "#252b38" }, ticks: { stroke: "#252b38" } },
        { stroke: "#9aa3b5", grid: { stroke: "#252b38" }, ticks: { stroke: "#252b38" }, size: 64, values: tickLabels },
      ],
      cursor: { sync: { key: "aeroform" }, drag: { x: true, y: false } },
      legend: { live: true },
      hooks: {
        drawClear: [spanAndEventHook],
        setScale: [(u) => { const p = state.plots.find((q) => q.u === u); if (p) placeLine(p); }],
        setCursor: [(u) => {
          if (hovered !== u || u.cursor.left == null || u.cursor.left < 0) return;
          setTime(u.posToVal(u.cursor.left, "x"), { fromPlot: true });
        }],
      },
    };
    const u = new uPlot(opts, joined, holder);
    u.over.addEventListener("mouseenter", () => { hovered = u; });
    u.over.addEventListener("mouseleave", () => { if (hovered === u) hovered = null; });
    const line = document.createElement("div");
    line.className = "frame-line";
    u.over.appendChild(line);
    const plot = { spec, u, line, values, cursor_t_s: null };
    state.plots.push(plot);
    placeLine(plot);
    return plot;
  }

  // the frame's time as a line on a plot, and the exact values at the frames shown
  function placeLine(plot) {
    const x = plot.u.valToPos(state.t_s, "x");
    plot.line.style.left = x + "px";
    plot.cursor_t_s = state.t_s;
    const parts = [];
    runs.forEach((run) => {
      const i = lastAtOrBefore(run.cursorT, state.t_s);
      const here = [];
      for (const c of plot.spec.columns) {
        const v = run.cursorColumn(c);
        if (v) here.push(c + " " + fmt(v[i], 6));
      }
      if (here.length) parts.push((runs.length > 1 ? run.name + ": " : "") + here.join(" · "));
    });
    plot.values.textContent = "at the frame: " + parts.join("   |   ");
  }

  for (const spec of first.plots) makePlot(spec, false);
  const adder = document.getElementById("add-column");
  const allColumns = [];
  for (const run of runs) for (const c of run.columnNames) if (!allColumns.includes(c)) allColumns.push(c);
  for (const c of allColumns) {
    const o = document.createElement("option");
    o.value = o.textContent = c;
    adder.appendChild(o);
  }
  adder.addEventListener("change", () => {
    if (adder.value) makePlot({ title: adder.value, columns: [adder.value] }, true);
    adder.value = "";
  });
  window.addEventListener("resize", () => {
    for (const p of state.plots) { p.u.setSize({ width: Math.max(300, plotsBox.clientWidth - 18), height: 190 }); placeLine(p); }
  });

  // ---- moving the cursor
  function setIndex(index, how) {
    state.index = Math.max(0, Math.min(stops.length - 1, Math.round(index)));
    state.t_s = stops[state.index];
    slider.value = String(state.index);
    showFrames();
    showReadouts();
    for (const p of state.plots) placeLine(p);
    if (!(how && how.keepPlaying)) stopPlaying();
  }
  function setTime(t, how) {
    setIndex(lastAtOrBefore(stops, t), how);
  }
  slider.addEventListener("input", () => setIndex(Number(slider.value)));

  // ---- play and pause: speed × view.video_fps frames a second
  const playButton = document.getElementById("play"), speedSelect = document.getElementById("speed");
  let last = 0, carry = 0;
  function tick(now) {
    if (!state.playing) return;
    carry += (now - last) / 1000 * state.speed * first.video_fps;
    last = now;
    if (carry >= 1) {
      const step = Math.floor(carry);
      carry -= step;
      if (state.index + step >= stops.length - 1) { setIndex(stops.length - 1); return; }
      setIndex(state.index + step, { keepPlaying: true });
    }
    requestAnimationFrame(tick);
  }
  function startPlaying() {
    if (state.index >= stops.length - 1) setIndex(0);
    state.playing = true;
    playButton.textContent = "❚❚";
    last = performance.now();
    carry = 0;
    requestAnimationFrame(tick);
  }
  function stopPlaying() {
    state.playing = false;
    playButton.textContent = "▶";
  }
  playButton.addEventListener("click", () => (state.playing ? stopPlaying() : startPlaying()));
  speedSelect.addEventListener("change", () => { state.speed = Number(speedSelect.value); });

  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    const step = e.shiftKey ? 10 : 1;
    const keys = {
      " ": () => (state.playing ? stopPlaying() : startPlaying()),
      ArrowLeft: () => setIndex(state.index - step), ArrowRight: () => setIndex(state.index + step),
      Home: () => setIndex(0), End: () => setIndex(stops.length - 1),
    };
    if (!keys[e.key]) return;
    e.preventDefault();  // also the slider's own arrow steps
    keys[e.key]();
  }, true);

  // ---- events, summary and scenes as tables
  const eventTable = document.getElementById("event-table");
  const eventRows = [];
  runs.forEach((run) => { for (const e of run.events) eventRows.push([e.t_s, run.name, e.label]); });
  for (const run of runs) {
    for (const [kind, spans] of Object.entries(run.spans)) {
      if (spans.length) eventRows.push([spans[0][0], run.name, kind.replace("_", " ") + ": " + spans.length + " span(s), first " + fmt(spans[0][0], 6) + "–" + fmt(spans[0][1], 6) + " s"]);
    }
  }
  eventRows.sort((a, b) => a[0] - b[0]);
  eventTable.innerHTML = "<tr><th>t [s]</th>" + (runs.length > 1 ? "<th>run</th>" : "") + "<th>event</th></tr>";
  for (const [t, name, label] of eventRows) {
    const tr = document.createElement("tr");
    const a = document.createElement("a");
    a.textContent = fmt(t, 7);
    a.addEventListener("click", () => setTime(t));
    const td = document.createElement("td");
    td.appendChild(a);
    tr.appendChild(td);
    for (const text of runs.length > 1 ? [name, label] : [label]) {
      const c = document.createElement("td");
      c.textContent = text;
      tr.appendChild(c);
    }
    eventTable.appendChild(tr);
  }
  if (!eventRows.length) eventTable.innerHTML = "<tr><td>none</td></tr>";

  function flatten(value, path, out) {
    if (value && typeof value === "object" && !Array.isArray(value)) {
      for (const [k, v] of Object.entries(value)) flatten(v, path ? path + "." + k : k, out);
    } else {
      out.set(path, value);
    }
    return out;
  }
  function show(v) {
    if (v === undefined) return "";
    if (typeof v === "number") return fmt(v, 8);
    if (Array.isArray(v)) return v.length > 12 ? "[" + v.slice(0, 12).map(show).join(", ") + ", … " + v.length + " values]" : "[" + v.map(show).join(", ") + "]";
    return v === null ? "null" : String(v);
  }
  const flat = runs.map((r) => flatten(r.summary, "", new Map()));
  const keys = [];
  for (const f of flat) for (const k of f.keys()) if (!keys.includes(k)) keys.push(k);
  const summaryTable = document.getElementById("summary-table");
  const headRow = document.createElement("tr");
  for (const h of ["key", ...runs.map((r) => r.name)]) { const th = document.createElement("th"); th.textContent = h; headRow.appendChild(th); }
  summaryTable.appendChild(headRow);
  let differing = 0;
  for (const key of keys) {
    const tr = document.createElement("tr");
    const texts = flat.map((f) => JSON.stringify(f.get(key)));
    if (runs.length > 1 && texts.some((t) => t !== texts[0])) { tr.className = "differs"; ++differing; }
    const k = document.createElement("td");
    k.className = "key";
    k.textContent = key;
    tr.appendChild(k);
    for (const f of flat) { const td = document.createElement("td"); td.className = "value"; td.textContent = show(f.get(key)); tr.appendChild(td); }
    summaryTable.appendChild(tr);
  }
  if (runs.length > 1) {
    const note = document.createElement("p");
    note.className = "keys";
    note.textContent = differing + " of " + keys.length + " entries differ (highlighted)";
    summaryTable.before(note);
  }
  const scenes = document.getElementById("scenes");
  for (const run of runs) {
    const d = document.createElement("details");
    const s = document.createElement("summary");
    s.textContent = "scene.resolved.toml of " + run.name + " (" + run.dir + ")";
    const pre = document.createElement("pre");
    pre.textContent = run.scene_toml;
    d.append(s, pre);
    scenes.appendChild(d);
  }

  // ---- start, and what the tests read (tests/review/review_test.mjs)
  setIndex(0);
  window.aeroformReview = {
    state, stops, errors,
    setIndex, setTime,
    runs: runs.map((r) => ({ name: r.name, frames: r.frames.count, cursor_t_s: Array.from(r.cursorT) })),
    plotCursors: () => state.plots.map((p) => ({ title: p.spec.title, t_s: p.cursor_t_s, left_px: parseFloat(p.line.style.left) })),
    valueAt: (run, column, i) => { const v = runs[run].cursorColumn(column); return v ? v[i] : null; },
    ready: true,
    ready_ms: performance.now(),  // since the page's navigation began (docs/manual.md measures it)
  };
})();
