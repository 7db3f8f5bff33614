// Headless-Chromium test of the web build in dist/.
//
//   node web/test.mjs [--dist DIR] [--out DIR] [--modes webgpu,webgl2] [--timeout-ms N]
//                     [--chromium /usr/bin/chromium] [--no-expect-backend] [--runs N]
//
// For each mode it serves DIST on 127.0.0.1 (an ephemeral port, from this process), starts Debian's
// Chromium with a new empty profile and that mode's flags, loads index.html, waits for the app's first
// frame and checks:
//   - the page logged no console error and threw no uncaught exception, and no request failed,
//   - the app started (index.html sets data-start-error on the canvas otherwise),
//   - wgpu got the backend the mode is meant to give (src/web.rs writes data-wgpu-backend),
//   - a screenshot of the canvas is not just the background colour.
// With --runs N each mode is started N times (a new browser and profile each time) and the
// first-frame times are summarised; the checks run on every start.
// It prints what it saw, writes OUT/<mode>.png, OUT/<mode>-gpu.txt (chrome://gpu) and
// OUT/report.json, and ends with
// "N passed, N failed"; the exit code is 1 if any check failed.

import { chromium } from "playwright-core";
import http from "node:http";
import fs from "node:fs";
import fsp from "node:fs/promises";
import os from "node:os";
import path from "node:path";

// ---------------------------------------------------------------- options
const here = path.dirname(new URL(import.meta.url).pathname);
const opts = {
  dist: path.resolve(here, "..", "dist"),
  out: path.resolve(here, "..", "screenshots", "web"),
  modes: ["webgpu", "webgl2"],
  timeoutMs: 120_000,
  chromium: process.env.CHROMIUM ?? "/usr/bin/chromium",
  expectBackend: true,
  runs: 1,
};
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i++) {
  const a = argv[i];
  const val = () => {
    if (i + 1 >= argv.length) die(`${a} needs a value`);
    return argv[++i];
  };
  if (a === "--dist") opts.dist = path.resolve(val());
  else if (a === "--out") opts.out = path.resolve(val());
  else if (a === "--modes") opts.modes = val().split(",").filter(Boolean);
  else if (a === "--timeout-ms") opts.timeoutMs = Number(val());
  else if (a === "--chromium") opts.chromium = val();
  else if (a === "--no-expect-backend") opts.expectBackend = false;
  else if (a === "--runs") opts.runs = Math.max(1, Number(val()));
  else die(`unknown argument ${a}`);
}

function die(msg) {
  console.error(`web/test.mjs: ${msg}`);
  process.exit(2);
}

// Flags every run gets: headless, no sandbox (we run as root), and nothing that phones home
// (the machine's network is closed; without these Chromium keeps trying, and failing, to connect).
const COMMON_FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

// What each mode adds, and the wgpu backend (wgpu::Backend's Debug name) it must give.
// Notes on how Playwright starts Chromium (seen with DEBUG=pw:browser, playwright-core 1.66):
// - it adds --enable-unsafe-swiftshader to every launch; we take it out again in the WebGPU mode
//   (ignoreDefaultArgs below) so that only the WebGL2 mode has it, as listed here. (Without it
//   Chromium 156 still gives WebGL2 on SwiftShader, through its deprecated automatic fallback,
//   and logs a warning that this fallback will go.);
// - it passes its own --enable-features=...; Chromium keeps only the last --enable-features, so in
//   the WebGPU mode ours (Vulkan) replaces Playwright's list. Screenshots still work.
const MODES = {
  // WebGPU on SwiftShader's Vulkan (CPU); ANGLE on Vulkan too, so both APIs share one device.
  webgpu: {
    flags: [
      "--enable-unsafe-webgpu",
      "--use-webgpu-adapter=swiftshader",
      "--enable-features=Vulkan",
      "--use-vulkan=swiftshader",
      "--use-angle=vulkan",
    ],
    backend: "BrowserWebGpu",
  },
  // No WebGPU adapter: wgpu falls back to WebGL2 (its GL backend) on SwiftShader via ANGLE.
  webgl2: {
    flags: ["--enable-unsafe-swiftshader"],
    backend: "Gl",
  },
  // Not run by default: the WebGPU browser, with the page asking for WebGL (index.html?backend=webgl).
  "webgl-forced": {
    flags: [
      "--enable-unsafe-webgpu",
      "--use-webgpu-adapter=swiftshader",
      "--enable-features=Vulkan",
      "--use-vulkan=swiftshader",
      "--use-angle=vulkan",
    ],
    query: "?backend=webgl",
    backend: "Gl",
  },
};

// Chromium ships SwiftShader's Vulkan driver; show it only that one, so that a Mesa Vulkan driver
// installed for other tests (lavapipe, from mesa-vulkan-drivers) does not change what the browser
// runs on. Seen here: with lavapipe visible, ANGLE picks it in the WebGPU mode and WebGL2 contexts
// then fail in the page (WebGPU itself still runs on SwiftShader).
const SWIFTSHADER_ICD = "/usr/lib/chromium/vk_swiftshader_icd.json";
const browserEnv = { ...process.env };
if (fs.existsSync(SWIFTSHADER_ICD) && !process.env.WEB_TEST_SYSTEM_VULKAN) {
  browserEnv.VK_ICD_FILENAMES = SWIFTSHADER_ICD;
  browserEnv.VK_DRIVER_FILES = SWIFTSHADER_ICD;
}

for (const m of opts.modes) if (!MODES[m]) die(`unknown mode ${m} (known: ${Object.keys(MODES).join(", ")})`);
if (!fs.existsSync(path.join(opts.dist, "index.html"))) die(`${opts.dist}/index.html not found: run scripts/web.sh build first`);
if (!fs.existsSync(opts.chromium)) die(`${opts.chromium} not found: apt-get install chromium (scripts/web.sh test does)`);

// ---------------------------------------------------------------- static server
const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".css": "text/css; charset=utf-8",
  ".png": "image/png",
  ".svg": "image/svg+xml",
  ".json": "application/json",
  ".ico": "image/x-icon",
};

function startServer(root) {
  const server = http.createServer(async (req, res) => {
    try {
      const url = new URL(req.url, "http://127.0.0.1");
      let rel = decodeURIComponent(url.pathname);
      if (rel.endsWith("/")) rel += "index.html";
      const file = path.join(root, path.normalize(rel));
      if (!file.startsWith(root + path.sep)) throw Object.assign(new Error("outside root"), { code: "ENOENT" });
      const body = await fsp.readFile(file);
      res.writeHead(200, {
        "content-type": MIME[path.extname(file)] ?? "application/octet-stream",
        "cache-control": "no-store",
      });
      res.end(body);
    } catch (err) {
      res.writeHead(err.code === "ENOENT" ? 404 : 500, { "content-type": "text/plain" });
      res.end(String(err.code ?? err));
    }
  });
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => resolve(server));
  });
}

// ---------------------------------------------------------------- pixel check
// Decodes the PNG in the page (createImageBitmap) and compares every pixel with the most common one.
async function analysePng(page, png) {
  return page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext("2d");
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    const counts = new Map();
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      counts.set(k, (counts.get(k) ?? 0) + 1);
    }
    let bg = 0, bgCount = -1;
    for (const [k, n] of counts) if (n > bgCount) { bg = k; bgCount = n; }
    const [br, bgG, bb] = [bg >> 16, (bg >> 8) & 255, bg & 255];
    let differing = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - br) + Math.abs(d[i + 1] - bgG) + Math.abs(d[i + 2] - bb) > 24) differing++;
    }
    const total = d.length / 4;
    return {
      width: bmp.width, height: bmp.height,
      background: "#" + bg.toString(16).padStart(6, "0"),
      distinctColours: counts.size,
      nonBackgroundPixels: differing,
      nonBackgroundFraction: differing / total,
    };
  }, png.toString("base64"));
}

// ---------------------------------------------------------------- one mode
async function runMode(mode, baseUrl, run) {
  const spec = MODES[mode];
  const result = { mode, run, flags: [...COMMON_FLAGS, ...spec.flags], checks: [], console: [] };
  const tag = opts.runs > 1 ? `${mode}#${run}` : mode;
  const check = (name, ok, detail = "") => {
    result.checks.push({ name, ok, detail });
    console.log(`  [${ok ? "pass" : "FAIL"}] ${tag}: ${name}${detail ? " - " + detail : ""}`);
  };

  const profile = await fsp.mkdtemp(path.join(os.tmpdir(), `yawlab-chromium-${mode}-`));
  let context;
  try {
    // launchPersistentContext is how Playwright takes our own (new, empty) --user-data-dir.
    context = await chromium.launchPersistentContext(profile, {
      executablePath: opts.chromium,
      headless: true,
      args: result.flags,
      // Playwright filters ignoreDefaultArgs out of our args too, so only ask for it where we do
      // not pass the flag ourselves.
      ignoreDefaultArgs: spec.flags.includes("--enable-unsafe-swiftshader") ? [] : ["--enable-unsafe-swiftshader"],
      env: browserEnv,
      viewport: { width: 1024, height: 640 },
      deviceScaleFactor: 1,
      timeout: 60_000,
    });
    const page = context.pages()[0] ?? (await context.newPage());
    const errors = [];
    page.on("console", (msg) => {
      const line = `${msg.type()}: ${msg.text()}`;
      result.console.push(line);
      if (msg.type() === "error") errors.push(line);
    });
    page.on("pageerror", (err) => errors.push(`uncaught: ${err.message}`));
    page.on("requestfailed", (req) => errors.push(`request failed: ${req.url()} ${req.failure()?.errorText ?? ""}`));
    page.on("response", (res) => { if (res.status() >= 400) errors.push(`HTTP ${res.status()}: ${res.url()}`); });

    const t0 = Date.now();
    await page.goto(baseUrl + (spec.query ?? ""), { waitUntil: "load", timeout: opts.timeoutMs });
    const canvas = page.locator("#yawlab_canvas");
    await page.waitForFunction(
      () => {
        const c = document.getElementById("yawlab_canvas");
        return c && (c.dataset.firstFrameMs || c.dataset.startError);
      },
      null,
      { timeout: opts.timeoutMs, polling: 100 },
    ).catch(() => {});
    result.wallMsToFirstFrame = Date.now() - t0;

    const state = await page.evaluate(async () => {
      const c = document.getElementById("yawlab_canvas");
      const wasm = performance.getEntriesByType("resource").find((e) => e.name.endsWith(".wasm"));
      // What the browser itself offers, independent of what wgpu chose.
      let webgpuAdapter = null;
      if (navigator.gpu) {
        try {
          const a = await navigator.gpu.requestAdapter();
          webgpuAdapter = a ? { vendor: a.info?.vendor, architecture: a.info?.architecture, description: a.info?.description } : "none";
        } catch (e) { webgpuAdapter = `error: ${e}`; }
      }
      let webgl2 = null;
      const gl = document.createElement("canvas").getContext("webgl2");
      if (gl) {
        const ext = gl.getExtension("WEBGL_debug_renderer_info");
        webgl2 = ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      }
      return {
        firstFrameMs: c?.dataset.firstFrameMs ? Number(c.dataset.firstFrameMs) : null,
        startError: c?.dataset.startError ?? null,
        backend: c?.dataset.wgpuBackend ?? null,
        adapter: c?.dataset.wgpuAdapter ?? null,
        canvasPx: c ? [c.width, c.height] : null,
        wasmFetchMs: wasm ? Math.round(wasm.responseEnd - wasm.startTime) : null,
        wasmBytes: wasm ? wasm.encodedBodySize || wasm.transferSize : null,
        hasNavigatorGpu: !!navigator.gpu,
        webgpuAdapter,
        webgl2,
        userAgent: navigator.userAgent,
      };
    });
    Object.assign(result, state);
    console.log(`  ${tag}: wgpu backend=${state.backend} adapter="${state.adapter}"`);
    console.log(`  ${tag}: browser offers navigator.gpu=${state.hasNavigatorGpu} adapter=${JSON.stringify(state.webgpuAdapter)} webgl2="${state.webgl2}"`);
    console.log(`  ${tag}: first frame at ${state.firstFrameMs} ms after navigation start (wall ${result.wallMsToFirstFrame} ms incl. goto; wasm fetch ${state.wasmFetchMs} ms)`);

    check("app started", !state.startError && state.firstFrameMs !== null,
      state.startError ? state.startError : state.firstFrameMs === null ? `no first frame within ${opts.timeoutMs} ms` : `first frame ${state.firstFrameMs} ms`);
    if (opts.expectBackend) {
      check(`wgpu backend is ${spec.backend}`, state.backend === spec.backend, `got ${state.backend}`);
    }

    await fsp.mkdir(opts.out, { recursive: true });
    const shotPath = path.join(opts.out, `${mode}.png`);
    const png = await canvas.screenshot({ path: shotPath, timeout: 30_000 });
    const px = await analysePng(page, png);
    result.screenshot = { path: shotPath, ...px };
    check("canvas screenshot shows more than the background",
      px.nonBackgroundFraction > 0.002 && px.distinctColours > 8,
      `${px.width}x${px.height}, bg ${px.background}, ${(100 * px.nonBackgroundFraction).toFixed(2)}% other pixels, ${px.distinctColours} colours -> ${shotPath}`);

    check("no console error, uncaught exception or failed request", errors.length === 0, errors.slice(0, 5).join(" | "));

    // What Chromium itself says about its GPU setup in this mode (for whoever debugs a failure).
    if (run === 1) {
      try {
        await page.goto("chrome://gpu", { timeout: 30_000 });
        await page.waitForTimeout(500);
        // The page is web components: walk the shadow roots for the text.
        const text = await page.evaluate(() => {
          const skip = new Set(["STYLE", "SCRIPT", "TEMPLATE"]);
          const block = new Set(["DIV", "TR", "LI", "H3", "P", "BR", "PRE"]);
          const walk = (root) => {
            let out = "";
            for (const n of root.childNodes) {
              if (n.nodeType === Node.TEXT_NODE) out += n.textContent;
              else if (n.nodeType === Node.ELEMENT_NODE && !skip.has(n.tagName)) {
                if (n.shadowRoot) out += walk(n.shadowRoot);
                out += walk(n);
                if (block.has(n.tagName)) out += "\n";
              }
            }
            return out;
          };
          return walk(document.body).replace(/\n\s*\n+/g, "\n");
        });
        const gpuPath = path.join(opts.out, `${mode}-gpu.txt`);
        await fsp.writeFile(gpuPath, text);
        result.gpuInfo = gpuPath;
      } catch (err) {
        result.gpuInfo = `chrome://gpu not read: ${err.message.split("\n")[0]}`;
      }
    }
  } catch (err) {
    check("run completed", false, String(err?.message ?? err).split("\n")[0]);
  } finally {
    await context?.close().catch(() => {});
    await fsp.rm(profile, { recursive: true, force: true }).catch(() => {});
  }
  return result;
}

// ---------------------------------------------------------------- main
const server = await startServer(opts.dist);
const baseUrl = `http://127.0.0.1:${server.address().port}/`;
console.log(`web/test.mjs: serving ${opts.dist} at ${baseUrl}; chromium ${opts.chromium}; modes ${opts.modes.join(", ")}`);
const results = [];
try {
  for (const mode of opts.modes) {
    for (let run = 1; run <= opts.runs; run++) results.push(await runMode(mode, baseUrl, run));
    const times = results.filter((r) => r.mode === mode && r.firstFrameMs != null).map((r) => r.firstFrameMs).sort((a, b) => a - b);
    if (opts.runs > 1 && times.length) {
      console.log(`  ${mode}: first frame over ${times.length} starts: min ${times[0]} ms, median ${times[Math.floor(times.length / 2)]} ms, max ${times.at(-1)} ms`);
    }
  }
} finally {
  server.close();
}
await fsp.mkdir(opts.out, { recursive: true });
await fsp.writeFile(path.join(opts.out, "report.json"), JSON.stringify(results, null, 2));
const all = results.flatMap((r) => r.checks);
const failed = all.filter((c) => !c.ok).length;
console.log(`report: ${path.join(opts.out, "report.json")}`);
console.log(`web: ${all.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
