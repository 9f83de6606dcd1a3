// The JugglerSession facade: what entry points (CLI juggle, web app, embed) drive.
// It owns the world, the director and the two policies; the director implements it.
import type { SceneSnapshot } from '../sim/snapshot';
import type { Hand, Pattern } from '../siteswap/types';
import type { BeatClock } from './director/clock';
import type { PolicyRole } from './policy';

export interface SessionOptions {
  /** Hand period in seconds (thesis Table 1: 0.5). */
  handPeriodS: number;
  /** Dwell ratio (thesis: 0.7). */
  dwellRatio: number;
  /** Horizontal wind acceleration on airborne balls, m/s². */
  windMps2: number;
  /**
   * Aim throws into the wind (release velocity corrected for the drift over the flight); default
   * true. False leaves the wind entirely to the catch, as in the thesis.
   */
  aimIntoWind?: boolean;
  /**
   * Execution noise at the release (docs/feasibility.md): 0 (the session's default) is the perfect
   * machine, 1 the documented human default (what the CLI and the app use), up to 10.
   */
  noiseScale?: number;
  /** Seed of the execution noise (a whole number, 0 to 2^32 - 1; default 0): same seed, same run. */
  seed?: number;
}

export interface SessionStats {
  simSeconds: number;
  catches: number;
  throws: number;
  drops: number;
  firstDropAt: number | null;
  /** Relative throw-velocity error |v - v̄| / |v̄| at release, over all throws so far. */
  throwVelocityError: { mean: number; max: number };
  /**
   * The same against v_aim, the velocity that lands on the catch point at the catch time from
   * where the ball was actually released (what the ball needs; a release off the throw point
   * aimed from there has none of the first error's position part).
   */
  throwAimedError: { mean: number; max: number };
  /** |catch point height − palm height| at each catch, m, over all catches so far. */
  catchHeightError: { mean: number; max: number };
  /**
   * How far the arm lay outside the throw env's start distribution when a throw began (the first
   * throw step of a hand after it was not throwing: src/env/handover.ts, against the default task
   * distribution the throw trained on): mean and max of the distance, and the share of those
   * starts that lay inside (distance 0). A throw starting far outside trained on nothing like it.
   */
  handoverDistance: { mean: number; max: number; inside: number };
}

/**
 * A change the director announces for the UI (throws, catches, drops with reasons); 'notice': a
 * policy failed and the reference controller took its role over (supervisedPolicy.ts).
 */
export interface SessionEvent {
  timeS: number;
  kind: 'throw' | 'catch' | 'drop' | 'pattern' | 'ball-added' | 'ball-removed' | 'error' | 'notice';
  hand?: Hand;
  ball?: number;
  value?: number;
  /** For a 'notice': the role whose policy the reference controller took over. */
  role?: PolicyRole;
  /** Wanted and achieved release velocity for throws, m/s. */
  wanted?: [number, number];
  achieved?: [number, number];
  message: string;
}

export interface JugglerSession {
  /** The director's beat clock: beat 0's time and the beat length, s. */
  readonly clock: BeatClock;
  /** Advance one 10 ms control step (physics + both policies + director). */
  step(): Promise<void>;
  snapshot(): SceneSnapshot;
  stats(): SessionStats;
  /** Events since the last call (drained). */
  drainEvents(): SessionEvent[];
  /** The pattern now juggled (the target of the last switch, or of an added or removed ball). */
  currentPattern(): Pattern;
  /**
   * Switch pattern while juggling (transition throws); returns a message on refusal. Text is
   * parsed here, with the director's messages for bad notation. After drops, when no transition
   * fits the balls left, the juggle starts the pattern afresh (docs/director.md); so do addBall
   * and removeBall.
   */
  setPattern(pattern: Pattern | string): { ok: true } | { ok: false; message: string };
  setWind(windMps2: number): void;
  addBall(): { ok: true } | { ok: false; message: string };
  removeBall(): { ok: true } | { ok: false; message: string };
}
