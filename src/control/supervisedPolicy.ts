// Policies under supervision: each act() result is checked (batch × actionSize values, all
// finite), and on the first failure (a throw, a wrong length, NaN or ±Infinity) that role is handed
// to the reference controller for the rest of the session, with a notice saying what failed.
// The session (supervisedSession.ts) shows the notices as events of kind 'notice'.
import type { Policy, PolicyRole } from './policy';

/** One policy replaced during a session: which, when, why, and by what. */
export interface PolicyNotice {
  /** Simulated time of the failing query, s. */
  timeS: number;
  role: PolicyRole;
  /** The policy that failed ("learned:catch"). */
  policy: string;
  /** The policy that took over ("reference:catch"). */
  replacement: string;
  /** What went wrong, in a few words ("learned:catch returned NaN as value 2 of 3"). */
  problem: string;
  /** The sentence for a person. */
  message: string;
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/** Why `actions` is not a valid answer to a query of `batch` rows, or null when it is. */
export function actionProblem(policy: Policy, actions: unknown, batch: number): string | null {
  const want = batch * policy.actionSize;
  if (!(actions instanceof Float32Array || actions instanceof Float64Array))
    return `${policy.name} returned ${actions === null ? 'null' : typeof actions}, not an array of actions`;
  if (actions.length !== want)
    return `${policy.name} returned ${actions.length} value${actions.length === 1 ? '' : 's'} for ${batch} × ${policy.actionSize}`;
  for (let k = 0; k < actions.length; k++)
    if (!Number.isFinite(actions[k]))
      return `${policy.name} returned ${actions[k]} as value ${k + 1} of ${want}`;
  return null;
}

/** Keeps the notices of one session and wraps its policies. */
export class PolicySupervisor {
  private readonly all: PolicyNotice[] = [];
  private unseen: PolicyNotice[] = [];

  constructor(
    /** The session's simulated time, s (for the notice). */
    private readonly nowS: () => number,
    /** What takes a failed role over: the reference controller. */
    private readonly fallbacks: { catch: Policy; throw: Policy },
  ) {}

  /** `policy`, checked on every query; the fallback itself (or its twin) is not wrapped. */
  supervise(policy: Policy): Policy {
    const fallback = this.fallbacks[policy.role];
    if (policy === fallback || policy.name === fallback.name) return policy;
    return new SupervisedPolicy(policy, fallback, (n) => this.record(n), this.nowS);
  }

  private record(notice: PolicyNotice): void {
    this.all.push(notice);
    this.unseen.push(notice);
  }

  /** Every notice of the session, oldest first. */
  notices(): readonly PolicyNotice[] {
    return this.all;
  }

  /** Notices since the last call. */
  drainNew(): PolicyNotice[] {
    const out = this.unseen;
    this.unseen = [];
    return out;
  }
}

const VERB: Record<PolicyRole, string> = { catch: 'catches', throw: 'throws' };

class SupervisedPolicy implements Policy {
  readonly role: PolicyRole;
  readonly obsSize: number;
  readonly actionSize: number;
  private failed = false;

  constructor(
    private readonly inner: Policy,
    private readonly fallback: Policy,
    private readonly report: (n: PolicyNotice) => void,
    private readonly nowS: () => number,
  ) {
    this.role = inner.role;
    this.obsSize = inner.obsSize;
    this.actionSize = inner.actionSize;
  }

  /** The policy answering now: the inner one until it fails, then the fallback. */
  get name(): string {
    return this.failed ? this.fallback.name : this.inner.name;
  }

  async act(obs: Float32Array, batch: number): Promise<Float32Array> {
    if (this.failed) return this.fallback.act(obs, batch);
    let problem: string | null;
    try {
      const actions = await this.inner.act(obs, batch);
      problem = actionProblem(this.inner, actions, batch);
      if (problem === null) return actions;
    } catch (e) {
      const text = errorText(e);
      problem = text.startsWith(this.inner.name) ? text : `${this.inner.name} failed: ${text}`;
    }
    this.failed = true;
    const timeS = this.nowS();
    this.report({
      timeS,
      role: this.role,
      policy: this.inner.name,
      replacement: this.fallback.name,
      problem,
      message:
        `The ${this.role} policy stopped working at ${timeS.toFixed(2)} s (${problem}); ` +
        `the reference controller ${VERB[this.role]} from now on.`,
    });
    return this.fallback.act(obs, batch);
  }
}
