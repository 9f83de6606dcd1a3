// What a policy pair sees in the juggler, for the diagnoses of
// docs/experiments/2026-12-17-catch-noise.md. Two reports, without noise (the perfect machine):
//   starts  the first throw observation of each throw whose wanted vertical release speed is at
//           least --min-want-vy m/s (so: the 9s of 9111 with 8), as 5th/50th/95th percentiles
//           of the palm (arm frame), its velocity, the hand angle, the wrist's speed and the
//           time left to the release: where the catch hands the arm over to the throw.
//   catch   every third catch query of the first --seconds: palm and ball position and velocity
//           (arm frame) and the wind the catch observes, one line each.
// Usage:
//   npx tsx scripts/policy-trace.ts starts|catch PATTERN [--policies DIR] [--wind A]
//     [--seconds S] [--min-want-vy V]
import { loadPolicyFolder } from '../src/cli/policyFolder';
import type { Policy } from '../src/control/policy';
import { judgeJuggle } from '../src/control/verdictRun';
import { handoverStateOfObservation } from '../src/env/handover';
import { catchObservationSpace, throwObservationSpace } from '../src/env/observations';
import { defaultJugglerDef } from '../src/sim/def';
import { parseSiteswap } from '../src/siteswap/index';

const USAGE =
  'usage: npx tsx scripts/policy-trace.ts starts|catch PATTERN [--policies DIR] [--wind A] [--seconds S] [--min-want-vy V]';

interface Args {
  mode: 'starts' | 'catch';
  pattern: string;
  policies: string;
  windMps2: number;
  seconds: number;
  minWantVy: number;
}

function fail(message: string): never {
  console.error(`policy-trace: ${message}\n${USAGE}`);
  process.exit(2);
}

function parse(argv: string[]): Args {
  const [mode, pattern, ...rest] = argv;
  if (mode !== 'starts' && mode !== 'catch') fail(`the first argument must be starts or catch`);
  if (!pattern) fail('no pattern given');
  const parsed = parseSiteswap(pattern);
  if (!parsed.ok)
    fail(`"${pattern}" is not a pattern: ${parsed.issues.map((i) => i.message).join('; ')}`);
  const a: Args = { mode, pattern, policies: 'policies', windMps2: 0, seconds: 20, minWantVy: 8 };
  const number = (flag: string, text: string | undefined, min: number): number => {
    const v = Number(text);
    if (text === undefined || !Number.isFinite(v) || v < min)
      fail(`${flag} wants a number of at least ${min}, got ${text ?? 'nothing'}`);
    return v;
  };
  for (let i = 0; i < rest.length; i++) {
    const flag = rest[i];
    if (flag === '--policies' && i + 1 < rest.length) a.policies = rest[++i];
    else if (flag === '--wind') a.windMps2 = number(flag, rest[++i], -50);
    else if (flag === '--seconds') a.seconds = number(flag, rest[++i], 0.01);
    else if (flag === '--min-want-vy') a.minWantVy = number(flag, rest[++i], -100);
    else fail(`unknown option ${flag}`);
  }
  return a;
}

/** `inner` with `see(obs row)` called on each observation it is asked about, in batch order. */
function watched(inner: Policy, see: (row: Float32Array) => void): Policy {
  return {
    name: inner.name,
    role: inner.role,
    obsSize: inner.obsSize,
    actionSize: inner.actionSize,
    act(obs, batch) {
      for (let b = 0; b < batch; b++) see(obs.subarray(b * inner.obsSize, (b + 1) * inner.obsSize));
      return inner.act(obs, batch);
    },
  };
}

function percentile(values: number[], q: number): number {
  const s = [...values].sort((x, y) => x - y);
  return s[Math.floor(q * (s.length - 1))];
}

const f = (x: number, digits = 3) => x.toFixed(digits).padStart(7);

async function main(): Promise<void> {
  const a = parse(process.argv.slice(2));
  const loaded = await loadPolicyFolder(a.policies);
  if (!loaded.ok) fail(loaded.message);
  let { catch: catchPolicy, throw: throwPolicy } = loaded.policies;
  const def = defaultJugglerDef();
  // Where each observation field is, from the observation spaces' names (src/env/observations.ts).
  const at = (names: string[]) => (name: string) => names.indexOf(name);
  const t = at(throwObservationSpace(def).names);
  const c = at(catchObservationSpace(def).names);
  const [left, wantVx, wantVy] = [t('time_left'), t('want_vx'), t('want_vy')];
  const starts: Float32Array[] = [];
  const lastLeft = new Map<string, number>(); // per wanted velocity: the time left last seen
  if (a.mode === 'starts')
    throwPolicy = watched(throwPolicy, (o) => {
      const key = `${o[wantVx].toFixed(2)},${o[wantVy].toFixed(2)}`;
      const before = lastLeft.get(key);
      if ((before === undefined || o[left] > before + 1e-6) && o[wantVy] >= a.minWantVy)
        starts.push(o.slice());
      lastLeft.set(key, o[left]);
    });
  let query = 0;
  if (a.mode === 'catch')
    catchPolicy = watched(catchPolicy, (o) => {
      query++;
      const v = (name: string, digits = 3) => f(o[c(name)], digits);
      if (query % 3 === 0)
        console.log(
          `query ${String(query).padStart(4)}  palm ${v('hand_x')} ${v('hand_y')}` +
            `  v ${v('hand_vx', 2)} ${v('hand_vy', 2)}  ball ${v('ball_x')} ${v('ball_y')}` +
            `  v ${v('ball_vx', 2)} ${v('ball_vy', 2)}  wind ${v('wind_x', 1)}`,
        );
    });
  const report = await judgeJuggle({
    patterns: [a.pattern],
    eachS: a.seconds,
    totalS: a.seconds,
    controller: 'learned',
    options: { handPeriodS: 0.5, dwellRatio: 0.7, windMps2: a.windMps2, noiseScale: 0 },
    policies: { catch: catchPolicy, throw: throwPolicy },
    def,
    nowMs: () => performance.now(),
  });
  console.log(`${a.pattern} for ${a.seconds} s, ${a.policies}: ${report.drops} drops`);
  if (a.mode === 'catch') return;
  console.log(`${starts.length} throws with a wanted vy of at least ${a.minWantVy} m/s`);
  if (starts.length === 0) return;
  // The arm's state at the handover, read as the handover distance reads it (src/env/handover.ts).
  const arm = handoverStateOfObservation;
  const columns: [string, (o: Float32Array) => number][] = [
    ['palm x, m', (o) => o[t('hand_x')]],
    ['palm y, m', (o) => o[t('hand_y')]],
    ['palm vx, m/s', (o) => arm(o).palmVx],
    ['palm vy, m/s', (o) => arm(o).palmVy],
    ['hand angle, rad', (o) => arm(o).handAngleRad],
    ['wrist speed, rad/s', (o) => arm(o).wristSpeedRadPerS],
    ['time left, s', (o) => o[left]],
  ];
  console.log(`${''.padEnd(20)}    5th    50th    95th`);
  for (const [name, get] of columns) {
    const v = starts.map(get);
    console.log(`${name.padEnd(20)}${[0.05, 0.5, 0.95].map((q) => f(percentile(v, q))).join(' ')}`);
  }
}

void main();
