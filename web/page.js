// The page (docs/web.md): HTML controls, the pointer, touch and keys, the shareable link in
// location.hash, and window.spacewalk, the JavaScript API, over the module's Page (the
// viewer's session). Every API call returns a promise; a failure rejects with the CLI's line.
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const canvas = $("canvas");
  let module = null;  // the emscripten module
  let page = null;    // its Page
  const steps = [];   // every step walked, [dx, dy] in screen units (the script's `step`)

  function say(text) {
    const m = $("message");
    m.textContent = text || "";
    m.hidden = !text;
  }
  // A module answer: "" or a value on success, "error: ..." on failure (thrown as Error).
  function check(answer) {
    if (typeof answer === "string" && answer.startsWith("error: ")) throw new Error(answer.slice(7));
    return answer;
  }
  function status() {
    $("status").textContent = page ? page.status() : "";
  }

  // ---- the shareable link: location.hash holds the view state (state.json's fields) ------
  let restoring = false;
  function linkText() {
    const s = JSON.parse(check(page.state()));
    delete s.point;  // derived from face and barycentric
    delete s.origin;
    return "#" + encodeURIComponent(JSON.stringify(s));
  }
  function updateLink() {
    if (!page || restoring || pending) return;
    const h = linkText();
    if (location.hash !== h) history.replaceState(null, "", h);
    $("link").href = h;
  }
  // The fragment: a view state (JSON, as the link writes it) or a bare shape spec ("#klein");
  // {state} or {spec}, null when empty.
  function readFragment(hash) {
    const text = decodeURIComponent(hash.replace(/^#/, ""));
    if (!text) return null;
    if (!text.trimStart().startsWith("{")) return { spec: text };
    try {
      return { state: JSON.parse(text) };
    } catch (e) {
      throw new Error("the link's view state is not valid JSON: " + e.message);
    }
  }
  function fromFragment(hash) {
    const f = readFragment(hash);
    if (!f) return;
    restoring = true;
    try {
      check(f.state ? page.setState(JSON.stringify(f.state)) : page.load(f.spec));
    } finally {
      restoring = false;
    }
  }

  // ---- files of your own, kept in this browser (IndexedDB) so that a link to one reopens ---
  const stored = new Set();  // names written into the module's files in this page
  let pending = null;        // a link's fragment waiting for the file it shows
  function filesDb() {
    return new Promise((resolve, reject) => {
      const r = indexedDB.open("spacewalk-files", 1);
      r.onupgradeneeded = () => r.result.createObjectStore("files");
      r.onsuccess = () => resolve(r.result);
      r.onerror = () => reject(r.error);
    });
  }
  function keepFile(name, data) {
    const bytes = typeof data === "string" ? new TextEncoder().encode(data) : data;
    return filesDb().then((db) => new Promise((resolve) => {
      const t = db.transaction("files", "readwrite");
      t.objectStore("files").put(bytes, name);
      t.oncomplete = t.onerror = t.onabort = () => {  // a full quota only loses the link
        db.close();
        resolve();
      };
    }), () => {});
  }
  function keptFile(name) {
    return filesDb().then((db) => new Promise((resolve) => {
      const r = db.transaction("files").objectStore("files").get(name);
      r.onsuccess = () => {
        db.close();
        resolve(r.result || null);
      };
      r.onerror = () => {
        db.close();
        resolve(null);
      };
    }), () => null);
  }
  // The file a mesh spec opens, or null for a built-in shape: "field:NAME[,scale=S][,step=K]"
  // or a name with an extension and no parameters.
  function fileOf(mesh) {
    if (typeof mesh !== "string") return null;
    if (mesh.startsWith("field:")) return mesh.slice(6).replace(/(,(scale|step)=[^,]*)+$/, "");
    return !mesh.includes(":") && /\.[A-Za-z0-9]+$/.test(mesh) ? mesh : null;
  }
  function fragmentMesh(hash) {
    try {
      const f = readFragment(hash);
      return f && (f.state ? f.state.mesh : f.spec);
    } catch (e) {
      return null;  // fromFragment says why
    }
  }

  // A link's fragment, opened: what it shows, or one message (the page keeps its view). A link
  // to a file of your own opens it from this browser's store, or waits until it is opened.
  async function openLink(hash) {
    try {
      const file = fileOf(fragmentMesh(hash));
      if (file && !stored.has(file)) {
        const bytes = await keptFile(file);
        if (!bytes) {
          pending = hash;
          say(`this link shows ${file}, a file of your own: open it (Open a file… or drop it ` +
              "on the canvas) and the view is restored");
          changed();  // the address bar keeps the link meanwhile (updateLink)
          return;
        }
        check(page.putFile(file, bytes));
        stored.add(file);
      }
      pending = null;
      fromFragment(hash);
      say("");
    } catch (e) {
      pending = null;
      say("this link cannot be opened: " + e.message);
    }
    changed();
  }

  // ---- what the controls show ------------------------------------------------------------
  function syncControls() {
    const s = JSON.parse(check(page.state()));
    $("spec").value = s.mesh;
    const name = s.mesh.split(":")[0];  // a built-in shape's name picks it in the list
    if ([...$("shape").options].some((o) => o.value === name)) $("shape").value = name;
    $("mode").value = s.settings.mode;
    $("strategy").value = String(s.settings.strategy);
    $("depth").checked = s.settings.depth;
    const k = JSON.parse(page.kind());
    $("strategy").disabled = !(k.simplex_dimension === 2 && k.dimension >= 4);
    $("mode").disabled = k.simplex_dimension > 2;
    status();
  }
  function changed() {
    syncControls();
    updateLink();
    redraw();
  }

  // ---- the canvas: the project's renderer draws a frame when something changed ----------
  let drawing = false, wanted = false, last = 0;
  // performance.now() (ms since navigation) when the module was instantiated, when the page
  // was ready (renderer made, torus loaded), when the first frame was drawn; how long that
  // frame's draw call took (the mesh's upload and the first use of each shader).
  const timing = { moduleMs: null, readyMs: null, firstFrameMs: null, firstDrawMs: null, frames: 0 };
  function redraw() {
    wanted = true;
    if (!drawing && page) {
      drawing = true;
      requestAnimationFrame(tick);
    }
  }
  // The canvas's drawing buffer at the size it is shown; [width, height] in pixels.
  function sizeCanvas() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    return [w, h];
  }
  function tick(now) {
    const [w, h] = sizeCanvas();
    const dt = last ? Math.min((now - last) / 1000, 0.1) : 0;
    last = now;
    wanted = false;
    let more = false;
    const t0 = performance.now();
    try {
      more = check(page.frame(dt, w, h)) === "1";
    } catch (e) {
      say(e.message);
    }
    timing.frames++;
    if (timing.firstFrameMs === null) {
      timing.firstFrameMs = performance.now();
      timing.firstDrawMs = timing.firstFrameMs - t0;
    }
    if (more || wanted) {
      requestAnimationFrame(tick);
    } else {
      drawing = false;
      last = 0;
    }
  }
  function run(f) {
    try {
      const r = f();
      say("");
      changed();
      return r;
    } catch (e) {
      say(e.message);
      throw e;
    }
  }
  function script(line) {
    return run(() => check(page.script(line)));
  }

  // ---- the API ---------------------------------------------------------------------------
  function walk(dx, dy) {
    check(page.walk(dx, dy));
    steps.push([dx, dy]);
  }
  function loadSpec(spec) {
    check(page.load(spec));
    steps.length = 0;
    pending = null;  // another mesh: the waiting link is given up
  }
  // A file's contents (text or bytes) under its name; images and volumes open as fields.
  function loadFile(name, data) {
    const base = check(page.putFile(name, data));
    const field = /\.(png|pgm|nrrd|nhdr)$/i.test(base);
    const waiting = pending && fileOf(fragmentMesh(pending)) === base ? pending : null;
    loadSpec(field ? "field:" + base : base);
    stored.add(base);
    if (waiting) fromFragment(waiting);  // the link that waited for this file
    return keepFile(base, data);
  }
  function traceRequest(r) {
    const q = Object.assign({}, r);
    delete q.start;
    const start = r.start;
    if (typeof start === "string") {  // "F:b0,b1,b2", as --start
      const m = /^\s*(\d+)\s*:(.*)$/.exec(start);
      if (!m) throw new Error("trace: start must be 'FACE:b0,b1,b2' or {face, barycentric}");
      q.face = Number(m[1]);
      q.barycentric = m[2].split(",").map(Number);
    } else if (start) {
      q.face = start.face;
      q.barycentric = start.barycentric;
    }
    return JSON.stringify(q);
  }
  const promise = (f) => (...a) => api.ready.then(() => run(() => f(...a)));
  const api = {
    ready: null,
    load: promise((spec) => loadSpec(String(spec))),
    loadText: promise((name, text) => loadFile(String(name), String(text))),
    loadBytes: promise((name, bytes) => loadFile(String(name), new Uint8Array(bytes))),
    place: promise((face, bary) => {
      const v = toVector(bary);
      try {
        check(page.place(Number(face), v));
      } finally {
        v.delete();
      }
    }),
    heading: promise((deg) => check(page.heading(Number(deg)))),
    walk: promise((dx, dy) => walk(Number(dx), Number(dy))),
    // Steps [[dx, dy], ...] one after another; the milliseconds they took (bench/web_page.py).
    stepMany: promise((walks) => {
      const t0 = performance.now();
      for (const [dx, dy] of walks) walk(Number(dx), Number(dy));
      return performance.now() - t0;
    }),
    script: promise((text) => check(page.script(String(text)))),
    state: promise(() => JSON.parse(check(page.state()))),
    setState: promise((s) => check(page.setState(typeof s === "string" ? s : JSON.stringify(s)))),
    trace: promise((r) => JSON.parse(check(page.trace(traceRequest(r || {}))))),
    traceText: promise((r) => check(page.trace(traceRequest(r || {})))),
    steps: () => steps.slice(),
    timing: () => Object.assign({}, timing),
    link: () => location.href,
  };
  function toVector(a) {
    const v = new module.VectorDouble();
    for (const x of a) v.push_back(Number(x));
    return v;
  }
  window.spacewalk = api;

  // ---- pointer, touch and keys -----------------------------------------------------------
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => {
    if (!page) return;
    canvas.setPointerCapture(e.pointerId);
    canvas.focus();
    drag = { x: e.clientX, y: e.clientY };
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (dx === 0 && dy === 0) return;
    const u = page.unitsPerPixel(canvas.clientHeight);  // screen y points down, the walk's up
    try {
      walk(dx * u, -dy * u);
      say("");
    } catch (err) {
      say(err.message);
    }
    redraw();
    scheduleLink();
  });
  const endDrag = () => {
    drag = null;
    if (page) changed();
  };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);
  canvas.addEventListener("keydown", (e) => {
    if (!page) return;
    const u = 10 * page.unitsPerPixel(canvas.clientHeight);
    const keys = {
      ArrowLeft: () => walk(-u, 0), ArrowRight: () => walk(u, 0),
      ArrowUp: () => walk(0, u), ArrowDown: () => walk(0, -u),
      q: () => check(page.heading(5)), e: () => check(page.heading(-5)),
      u: () => check(page.script("undo")), r: () => check(page.script("reset")),
    };
    const f = keys[e.key];
    if (!f) return;
    e.preventDefault();
    try {
      run(f);
    } catch (err) { /* said */ }
  });
  let linkTimer = 0;
  function scheduleLink() {
    if (!linkTimer)
      linkTimer = setTimeout(() => {
        linkTimer = 0;
        changed();
      }, 150);
  }

  // ---- the controls ----------------------------------------------------------------------
  function fillShapes() {
    const shapes = JSON.parse(check(module.Page.shapes()));
    const sel = $("shape");
    for (const s of shapes) {
      const o = document.createElement("option");
      o.value = s.name;
      o.textContent = s.name;
      o.title = s.description + (s.params.length ? "\nparameters: " +
          s.params.map((p) => `${p.name}=${p.default} (${p.doc})`).join("; ") : "");
      sel.appendChild(o);
    }
    sel.addEventListener("change", () => {
      $("spec").value = sel.value;
      ui(() => loadSpec(sel.value));
    });
  }
  function ui(f) {
    try {
      run(f);
    } catch (e) { /* said in the page */ }
  }
  function readFile(file) {
    file.arrayBuffer().then((b) => ui(() => loadFile(file.name, new Uint8Array(b))),
                            (e) => say(`${file.name}: cannot be read (${e.message})`));
  }
  function wireControls() {
    $("load").addEventListener("click", () => ui(() => loadSpec($("spec").value.trim())));
    $("spec").addEventListener("keydown", (e) => {
      if (e.key === "Enter") ui(() => loadSpec($("spec").value.trim()));
    });
    $("file").addEventListener("change", (e) => {
      if (e.target.files.length) readFile(e.target.files[0]);
      e.target.value = "";
    });
    const stage = $("stage");
    stage.addEventListener("dragover", (e) => {
      e.preventDefault();
      $("drop").hidden = false;
    });
    stage.addEventListener("dragleave", () => ($("drop").hidden = true));
    stage.addEventListener("drop", (e) => {
      e.preventDefault();
      $("drop").hidden = true;
      if (e.dataTransfer.files.length) readFile(e.dataTransfer.files[0]);
    });
    $("mode").addEventListener("change", () => ui(() => check(page.script("mode " + $("mode").value))));
    $("strategy").addEventListener("change",
        () => ui(() => check(page.script("strategy " + $("strategy").value))));
    $("depth").addEventListener("change",
        () => ui(() => check(page.script("depth " + ($("depth").checked ? "on" : "off")))));
    $("fan").addEventListener("click", () => ui(() => check(page.script(
        `family fan ${Number($("fan-count").value)} 360 ${Number($("fan-length").value)}`))));
    $("fan-clear").addEventListener("click", () => ui(() => check(page.script("family clear"))));
    $("undo").addEventListener("click", () => ui(() => check(page.script("undo"))));
    $("screenshot").addEventListener("click", () => {
      canvas.toBlob((b) => {
        const a = document.createElement("a");
        a.href = URL.createObjectURL(b);
        a.download = "spacewalk.png";
        a.click();
        URL.revokeObjectURL(a.href);
      }, "image/png");
    });
    window.addEventListener("hashchange", () => openLink(location.hash));
    window.addEventListener("resize", redraw);
  }

  // The canvas takes its shown size before its context is made, so the first frame
  // reallocates no drawing buffer.
  sizeCanvas();
  api.ready = createSpacewalk({ canvas: canvas }).then((m) => {
    timing.moduleMs = performance.now();
    module = m;
    page = new m.Page();
    const gl = page.attach("#canvas");
    fillShapes();
    wireControls();
    check(page.load("torus"));
    const opened = location.hash.length > 1 ? openLink(location.hash) : Promise.resolve(changed());
    return opened.then(() => {
      if (gl) say(gl.slice(7));  // no WebGL2: the API still walks
      timing.readyMs = performance.now();
      return api;
    });
  });
})();
