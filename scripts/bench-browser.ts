// Browser benchmark: main-thread script time per frame of the app in headless Chromium (SwiftShader
// WebGL) for a 9-ball pattern, from a Chromium trace (wall and CPU time of Scripting events per
// animation frame) and the app's own timers. Run after `npx vite build`; options in USAGE below.
import { ACTION_SIZE } from '../src/env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../src/env/observations';
import { currentEnvSpec } from '../src/env/spec';
import { openBrowser, waitFrames } from '../tests/browser/harness';
import { mlpModel } from '../tests/browser/onnxFixture';

/**
 * Stand-in learned policies for timing only: random-weight MLPs of the thesis's size (512, 256), as
 * heavy per query as trained ones; they do not juggle (balls drop), so only the cost is meaningful.
 */
function fixturePolicyFiles(): Record<string, Buffer> {
  const spec = currentEnvSpec();
  const files: Record<string, Buffer> = {};
  for (const [role, obsSize, seed] of [
    ['catch', CATCH_OBS_SIZE, 1],
    ['throw', THROW_OBS_SIZE, 2],
  ] as const) {
    files[`${role}.onnx`] = Buffer.from(mlpModel(obsSize, [512, 256], ACTION_SIZE, seed));
    files[`${role}.json`] = Buffer.from(
      JSON.stringify({
        format: 'cascade-policy/1',
        name: role,
        onnx: `${role}.onnx`,
        opset: 17,
        inputName: 'obs',
        outputName: 'action',
        envSpecHash: spec.sha256,
        observation: spec.envs[role].observation,
        action: spec.envs[role].action,
      }),
    );
  }
  files['manifest.json'] = Buffer.from(JSON.stringify({ files: Object.keys(files) }));
  return files;
}

const USAGE = `npx tsx scripts/bench-browser.ts [--json] [--pattern 9] [--seconds 10]
  [--controller learned|reference] [--viewport 1280x900] [--warmup 3] [--speed 1]
  [--warmup-sim S]      wait until S simulated seconds before measuring
  [--measure-speed X]   then measure at X× real time (set through the page's speed slider)
  [--trace-summary]     trace event totals by name, to stderr
  [--fixture-policies]  random 512/256 MLP actors in place of policies/ (times the learned path)`;

function arg(name: string, fallback: string): string {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

/** Trace event names DevTools counts as "Scripting" on the renderer main thread. */
const SCRIPT_EVENTS = new Set([
  'FunctionCall',
  'FireAnimationFrame',
  'RunMicrotasks',
  'EvaluateScript',
  'TimerFire',
  'EventDispatch',
  'v8.compile',
  'v8.compileModule',
  'V8.GCScavenger',
  'MajorGC',
  'MinorGC',
]);

interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  /** Thread (CPU) time of the event, µs, where the trace has it. */
  tdur?: number;
  args?: { name?: string };
}

/**
 * Main-thread script time per frame from a Chromium trace, binned by animation-frame start: `wallMs`
 * is the union of Scripting intervals on the page's CrRendererMain thread (nested events counted
 * once), `cpuMs` the thread CPU time (`tdur`) of the outermost ones. On a loaded machine the wall
 * figure includes time the thread was runnable but not running; the CPU figure does not.
 */
function scriptPerFrameFromTrace(events: TraceEvent[]): { wallMs: number[]; cpuMs: number[] } {
  const mains = events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  let best = { wallMs: [] as number[], cpuMs: [] as number[] };
  for (const main of mains) {
    const onMain = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X');
    const frames = onMain
      .filter((e) => e.name === 'FireAnimationFrame')
      .map((e) => e.ts)
      .sort((a, b) => a - b);
    if (frames.length < 3) continue;
    const scripts = onMain
      .filter((e) => SCRIPT_EVENTS.has(e.name) && (e.dur ?? 0) > 0)
      .sort((a, b) => a.ts - b.ts);
    // Outermost events: not inside an earlier one. Their spans never overlap.
    const outer: TraceEvent[] = [];
    let end = -Infinity;
    for (const e of scripts) {
      if (e.ts >= end) {
        outer.push(e);
        end = e.ts + (e.dur ?? 0);
      } else end = Math.max(end, e.ts + (e.dur ?? 0));
    }
    const wallMs: number[] = [];
    const cpuMs: number[] = [];
    let k = 0;
    for (let f = 0; f + 1 < frames.length; f++) {
      const [start, stop] = [frames[f], frames[f + 1]];
      let wall = 0;
      let cpu = 0;
      while (k < outer.length && outer[k].ts < start) k++;
      for (let j = k; j < outer.length && outer[j].ts < stop; j++) {
        wall += outer[j].dur ?? 0;
        cpu += outer[j].tdur ?? outer[j].dur ?? 0;
      }
      wallMs.push(wall / 1000);
      cpuMs.push(cpu / 1000);
    }
    if (wallMs.length > best.wallMs.length) best = { wallMs, cpuMs };
  }
  return best;
}

function quantile(sorted: number[], q: number): number {
  if (sorted.length === 0) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))));
  return sorted[i];
}

async function main(): Promise<number> {
  const pattern = arg('pattern', '9');
  const seconds = Number(arg('seconds', '10'));
  const controller = arg('controller', 'learned');
  const warmupS = Number(arg('warmup', '3'));
  // Below 1×, a pattern the body cannot sustain stays in the air longer in wall time; the per-step
  // and per-render medians are then combined into a 60 fps frame (see scriptMsPerFrameAt60fps).
  const speed = arg('speed', '1');
  // Warm up at `speed`, then measure at `--measure-speed` (set through the page's speed slider), so
  // a slow-motion measurement still starts with every ball in the air.
  const measureSpeed = arg('measure-speed', '');
  const warmupSimS = Number(arg('warmup-sim', '0'));
  const json = process.argv.includes('--json');
  const fixture = process.argv.includes('--fixture-policies');
  if (process.argv.includes('--help')) {
    process.stderr.write(`${USAGE}\n`);
    return 0;
  }
  if (!Number.isFinite(seconds) || seconds <= 0) {
    process.stderr.write(`bench-browser: --seconds must be a positive number\n${USAGE}\n`);
    return 2;
  }
  const b = await openBrowser();
  try {
    const page = await b.context.newPage();
    const [vw, vh] = arg('viewport', '1280x900').split('x').map(Number);
    await page.setViewportSize({ width: vw || 1280, height: vh || 900 });
    if (fixture) {
      const files = fixturePolicyFiles();
      await page.route('**/policies/**', (route) => {
        const name = new URL(route.request().url()).pathname.split('/').pop() ?? '';
        const body = files[name];
        return body ? route.fulfill({ body }) : route.fulfill({ status: 404, body: '' });
      });
    }
    const cdp = await b.context.newCDPSession(page);
    await cdp.send('Performance.enable');
    // noise=0: the perfect machine, so the 9 balls stay up and the frames time a full juggle (at
    // the app's default, the human noise, a 9 soon drops balls and the loop has less to do).
    await page.goto(
      `${b.baseUrl}?pattern=${encodeURIComponent(pattern)}&controller=${controller}&speed=${speed}&noise=0`,
    );
    await page.waitForFunction(() => 'cascadeDebug' in globalThis);
    // Let the policies load and the first start-up throws settle before measuring.
    await page.waitForTimeout(warmupS * 1000);
    await waitFrames(page, 5);
    if (warmupSimS > 0)
      await page.waitForFunction(
        (t) =>
          ((
            globalThis as unknown as { cascadeDebug: { stats(): { simSeconds: number } | null } }
          ).cascadeDebug.stats()?.simSeconds ?? 0) >= t,
        warmupSimS,
        { timeout: 600_000 },
      );
    if (measureSpeed) await page.locator('#speed').fill(measureSpeed);
    type Dbg = {
      cascadeDebug: {
        frames(): number;
        frameWorkMs(): number[];
        controller(): string;
        stats(): unknown;
        stepMs(): number[];
        renderMs(): number[];
      };
    };
    const metrics = async (): Promise<Record<string, number>> => {
      const r = (await cdp.send('Performance.getMetrics')) as {
        metrics: { name: string; value: number }[];
      };
      return Object.fromEntries(r.metrics.map((m) => [m.name, m.value]));
    };
    const traceEvents: TraceEvent[] = [];
    // playwright-core types trace events as string maps; they carry numbers (ts, dur, pid, tid).
    cdp.on('Tracing.dataCollected', (e) =>
      traceEvents.push(...(e.value as unknown as TraceEvent[])),
    );
    await cdp.send('Tracing.start', {
      categories: 'devtools.timeline,v8,disabled-by-default-devtools.timeline',
      transferMode: 'ReportEvents',
    });
    const m0 = await metrics();
    const f0 = await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.frames());
    await page.waitForTimeout(seconds * 1000);
    const m1 = await metrics();
    const traced = new Promise<void>((ok) => cdp.once('Tracing.tracingComplete', () => ok()));
    await cdp.send('Tracing.end');
    await traced;
    const perFrame = scriptPerFrameFromTrace(traceEvents);
    const traceFrames = perFrame.wallMs.sort((a, c) => a - c);
    const traceCpu = perFrame.cpuMs.sort((a, c) => a - c);
    if (process.argv.includes('--trace-summary')) {
      // Total duration by event name (nested events overlap their parents), largest first.
      const totals = new Map<string, number>();
      for (const e of traceEvents)
        if (e.ph === 'X') totals.set(e.name, (totals.get(e.name) ?? 0) + (e.dur ?? 0) / 1000);
      const top = [...totals].sort((a, c) => c[1] - a[1]).slice(0, 25);
      for (const [name, ms] of top)
        process.stderr.write(`${ms.toFixed(1).padStart(9)} ms  ${name}\n`);
    }
    const f1 = await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.frames());
    const work = await page.evaluate(() =>
      (globalThis as unknown as Dbg).cascadeDebug.frameWorkMs(),
    );
    const used = await page.evaluate(() =>
      (globalThis as unknown as Dbg).cascadeDebug.controller(),
    );
    const stats = await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.stats());
    const stepMs = await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.stepMs());
    const renderMs = await page.evaluate(() =>
      (globalThis as unknown as Dbg).cascadeDebug.renderMs(),
    );
    // Timed while the page keeps animating; 200 queries of both roles for both arms.
    const policyQueryMs = await page.evaluate(() =>
      (
        globalThis as unknown as { cascadeDebug: { timePolicyQueries(n: number): Promise<number> } }
      ).cascadeDebug.timePolicyQueries(200),
    );
    // 300 steps back to back with the animation paused: the step cost without frames in between.
    const pausedStepMs = await page.evaluate(() =>
      (
        globalThis as unknown as { cascadeDebug: { timeSteps(n: number): Promise<number | null> } }
      ).cascadeDebug.timeSteps(300),
    );
    const frames = f1 - f0;
    const wallS = m1.Timestamp - m0.Timestamp;
    const recent = (xs: number[]): number[] => xs.slice(-Math.max(1, frames)).sort((a, c) => a - c);
    const sorted = recent(work);
    // Steps are recorded one by one (the last 600, i.e. the end of the window).
    const sortedSteps = [...stepMs].sort((a, c) => a - c);
    const medianStepMs = quantile(sortedSteps, 0.5);
    const p95StepMs = quantile(sortedSteps, 0.95);
    const medianRenderMs = quantile(recent(renderMs), 0.5);
    // At 60 frames a second a frame runs 100/60 steps of 10 ms on average.
    const at60fpsMs = medianRenderMs + (100 / 60) * medianStepMs;
    const result = {
      pattern,
      speed: Number(speed),
      measureSpeed: measureSpeed ? Number(measureSpeed) : Number(speed),
      controller: used,
      fixturePolicies: fixture,
      medianPolicyQueryMsPerStep: policyQueryMs,
      medianPausedStepMs: pausedStepMs,
      frames,
      fps: frames / wallS,
      tracedFrames: traceFrames.length,
      medianTracedScriptMsPerFrame: quantile(traceFrames, 0.5),
      p95TracedScriptMsPerFrame: quantile(traceFrames, 0.95),
      medianTracedScriptCpuMsPerFrame: quantile(traceCpu, 0.5),
      p95TracedScriptCpuMsPerFrame: quantile(traceCpu, 0.95),
      medianFrameWorkMs: quantile(sorted, 0.5),
      p95FrameWorkMs: quantile(sorted, 0.95),
      medianStepMs,
      p95StepMs,
      medianRenderMs,
      scriptMsPerFrameAt60fps: at60fpsMs,
      scriptMsPerFrame: ((m1.ScriptDuration - m0.ScriptDuration) * 1000) / Math.max(1, frames),
      taskMsPerFrame: ((m1.TaskDuration - m0.TaskDuration) * 1000) / Math.max(1, frames),
      stats,
      errors: b.errors,
    };
    if (json) process.stdout.write(`${JSON.stringify(result)}\n`);
    else {
      process.stderr.write(
        `pattern ${pattern} (${used}): ${frames} frames in ${wallS.toFixed(1)} s (${result.fps.toFixed(1)} fps)\n` +
          `traced main-thread script per frame: median ${quantile(traceFrames, 0.5).toFixed(2)} ms, p95 ${quantile(traceFrames, 0.95).toFixed(2)} ms over ${traceFrames.length} frames\n` +
          `  of which on the CPU (thread time): median ${quantile(traceCpu, 0.5).toFixed(2)} ms, p95 ${quantile(traceCpu, 0.95).toFixed(2)} ms\n` +
          `frame work: median ${result.medianFrameWorkMs.toFixed(2)} ms, p95 ${result.p95FrameWorkMs.toFixed(2)} ms\n` +
          `median step ${medianStepMs.toFixed(3)} ms (p95 ${p95StepMs.toFixed(2)}), median render+panel ${medianRenderMs.toFixed(2)} ms -> ${at60fpsMs.toFixed(2)} ms per frame at 60 fps\n` +
          `policy queries (catch + throw, batch 2): median ${policyQueryMs.toFixed(3)} ms per step\n` +
          `steps back to back (paused): median ${(pausedStepMs ?? NaN).toFixed(3)} ms\n` +
          `Chromium ScriptDuration ${result.scriptMsPerFrame.toFixed(2)} ms/frame, TaskDuration ${result.taskMsPerFrame.toFixed(2)} ms/frame\n`,
      );
    }
    return 0;
  } finally {
    await b.close();
  }
}

main().then(
  (code) => process.exit(code),
  (e: unknown) => {
    process.stderr.write(`bench-browser: ${e instanceof Error ? e.message : String(e)}\n`);
    process.exit(1);
  },
);
