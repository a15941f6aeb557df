"""The page's budgets (docs/BENCHMARKS.md, "Web page"): the size of spacewalk.wasm +
spacewalk.js; the time from navigation to the first frame of the torus (performance.now() of
the page's first drawn frame), in fresh headless Chromium sessions; the mean time of a
walk() step on the 1M-face torus of bench_step, called from JavaScript, against the native
app::Session::step of bench_session (BM_SessionStep, same mesh, steps and turns); both after
WARM_STEPS untimed steps (the first builds the crossing budget's data of the mesh).

usage: /usr/bin/python3 bench/web_page.py OUT_WEB [BENCH_SESSION_EXE]   (prints JSON)
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "web"))
import test_page  # noqa: E402  (the browser and the server of the tests)

LOADS = 3
STEPS = 5000
# Untimed steps first (as bench_session's kWarmSteps): the browser runs new WebAssembly with its
# baseline compiler and optimises the hot functions in the background as they run.
WARM_STEPS = 20000

STEP_JS = """window.spacewalk.load("torus:R=1,r=0.4,res=1000x500")
.then(() => window.spacewalk.walk(0.006, 0))  // untimed, as bench_session's first step
.then(async () => {
  const warm = arguments[0], n = arguments[1];
  let heading = 0, k = 0;
  const batch = (count) => {
    const walks = [];
    for (let i = 0; i < count; i++, k++) {
      heading += 0.05 * Math.sin(0.7 * k);  // bench_session.cpp turns the same way
      walks.push([0.006 * Math.cos(heading), 0.006 * Math.sin(heading)]);
    }
    return window.spacewalk.stepMany(walks);
  };
  for (let done = 0; done < warm; done += 5000) await batch(Math.min(5000, warm - done));
  return batch(n);
})"""


def main():
    web = sys.argv[1]
    out = {"wasm_bytes": os.path.getsize(os.path.join(web, "spacewalk.wasm")),
           "js_bytes": os.path.getsize(os.path.join(web, "spacewalk.js"))}
    out["wasm_plus_js_mb"] = (out["wasm_bytes"] + out["js_bytes"]) / 1e6
    server, url = test_page.serve(web)
    firsts = []
    for _ in range(LOADS):
        with tempfile.TemporaryDirectory() as tmp:
            d = test_page.browser(os.path.join(tmp, "profile"))
            try:
                page = test_page.Page(d, url)
                page.value(test_page.CANVAS_PIXELS)
                firsts.append(d.execute_script("return window.spacewalk.timing()"))
                if _ == 0:
                    ms = page.value(STEP_JS, WARM_STEPS, STEPS)
                    out["page_step_mean_us"] = 1000 * ms / STEPS
            finally:
                d.quit()
    server.shutdown()
    out["first_frame_ms"] = sorted(t["firstFrameMs"] for t in firsts)
    # Where the time went: module instantiated, page ready, first frame; its draw call.
    out["first_frame_phases_ms"] = [
        {k: round(t[k]) for k in ("moduleMs", "readyMs", "firstFrameMs", "firstDrawMs")}
        for t in firsts]
    if len(sys.argv) > 2:
        r = subprocess.run([sys.argv[2], "--benchmark_format=json"], capture_output=True,
                           text=True, check=True)
        native = json.loads(r.stdout)["benchmarks"][0]["mean_us"]
        out["native_step_mean_us"] = native
        out["page_over_native"] = out["page_step_mean_us"] / native
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
