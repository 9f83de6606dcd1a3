// The page's juggler over its life: which controller drives it (the reference at once, the learned
// policies once they arrive), fresh starts (new hand period, dwell, noise, seed or controller), switches to a
// parsed pattern, balls added and removed, and following the pattern the director juggles now.
// No DOM: the page hears of each change through the hooks.
import type { PolicyRole } from '../../control/policy';
import type { JugglerSession } from '../../control/session';
import type { Pattern } from '../../siteswap/types';
import {
  createSession,
  parsePattern,
  referenceController,
  sessionOptionsOf,
  type Controller,
} from '../runtime/jugglerFactory';
import type { ControllerState } from './learnedPolicies';
import type { LoadResult } from '../runtime/policyLoader';
import { DEFAULT_SETTINGS, type AppSettings } from '../runtime/urlState';

export interface LifecycleHooks {
  notice(message: string): void;
  /** A fresh session juggles `pattern` (its books start at zero). */
  started(session: JugglerSession, pattern: Pattern): void;
  /** The running session now juggles `pattern` (a switch, a ball added or removed). */
  followed(pattern: Pattern): void;
}

export class SessionLifecycle {
  private current: JugglerSession | null = null;
  private readonly reference = referenceController();
  private learned: Controller | null = null;
  private learnedProblem: string | null = null;
  private policiesLoading = true;
  /** Roles whose policy failed in the current session (the reference controller took them). */
  private replaced: PolicyRole[] = [];
  private replacedWhy: string | null = null;
  /** The last pattern a session started on or followed: what a failed start falls back to. */
  private lastGood: Pattern | null = null;

  constructor(
    /** The page's settings, shared; `settings.pattern` follows the pattern juggled. */
    private readonly settings: AppSettings,
    /** `settings.pattern`, parsed (its `input` is that text). */
    private pattern: Pattern,
    private readonly hooks: LifecycleHooks,
  ) {}

  /** The session shown (null until one starts). */
  get session(): JugglerSession | null {
    return this.current;
  }

  activeController(): Controller {
    return this.settings.controller === 'learned' && this.learned ? this.learned : this.reference;
  }

  controllerState(): ControllerState {
    return {
      active: this.activeController().kind,
      wanted: this.settings.controller,
      problem: this.learnedProblem,
      loading: this.policiesLoading,
      replaced: [...this.replaced],
      replacedWhy: this.replacedWhy,
    };
  }

  /**
   * Starts `pattern` (the Restart button passes the field's; default the settings' pattern) from
   * scratch with the current timing and controller. When it cannot start (a pattern this body
   * cannot juggle), one notice, and the last good pattern (or the default) juggles instead: the
   * page never stays without a juggler.
   */
  restart(pattern?: Pattern): void {
    if (pattern) {
      this.pattern = pattern;
      this.settings.pattern = pattern.input;
    }
    const created = createSession(
      this.pattern,
      sessionOptionsOf(this.settings),
      this.activeController(),
    );
    if (created.ok) {
      this.began(created.session, this.pattern);
      return;
    }
    const fallback = this.fallbackPattern();
    if (!fallback || fallback.normalized === this.pattern.normalized) {
      this.hooks.notice(created.message);
      return;
    }
    this.hooks.notice(`${created.message}; juggling ${fallback.input} instead.`);
    this.pattern = fallback;
    this.settings.pattern = fallback.input;
    const again = createSession(fallback, sessionOptionsOf(this.settings), this.activeController());
    if (!again.ok) {
      this.hooks.notice(again.message);
      return;
    }
    this.began(again.session, fallback);
  }

  private began(session: JugglerSession, pattern: Pattern): void {
    this.current = session;
    this.replaced = [];
    this.replacedWhy = null;
    this.lastGood = pattern;
    this.hooks.started(session, pattern);
  }

  private fallbackPattern(): Pattern | null {
    if (this.lastGood) return this.lastGood;
    const d = parsePattern(DEFAULT_SETTINGS.pattern);
    return d.ok ? d.value : null;
  }

  /**
   * Switches the running juggler to `pattern` with transition throws (starts it when none runs);
   * the pattern it juggles already is no switch.
   */
  switchTo(pattern: Pattern): void {
    const session = this.current;
    if (!session) {
      this.pattern = pattern;
      this.settings.pattern = pattern.input;
      this.restart();
      return;
    }
    // Enter on the pattern juggled now: nothing to switch (the director would report "3 -> 3").
    if (pattern.normalized === session.currentPattern().normalized) return;
    const r = session.setPattern(pattern);
    if (!r.ok) {
      this.hooks.notice(`Cannot switch to “${pattern.input}” while juggling: ${r.message}`);
      return;
    }
    this.follow();
  }

  /** Adds or removes a ball through the director; the pattern juggled then, or null if refused. */
  changeBalls(kind: 'add' | 'remove'): Pattern | null {
    const session = this.current;
    if (!session) return null;
    const r = kind === 'add' ? session.addBall() : session.removeBall();
    if (!r.ok) {
      this.hooks.notice(r.message);
      return null;
    }
    return session.currentPattern();
  }

  /** Takes up the pattern the director juggles now, if it changed. */
  follow(): void {
    if (!this.current) return;
    const now = this.current.currentPattern();
    if (now.normalized === this.pattern.normalized) return;
    this.pattern = now;
    this.lastGood = now;
    this.settings.pattern = now.input;
    this.hooks.followed(now);
  }

  /**
   * A policy of the running session failed and the reference controller took its role over (a
   * 'notice' event): one notice, and the badge says which role (controllerState().replaced).
   */
  policyReplaced(role: PolicyRole, message: string): void {
    if (!this.replaced.includes(role)) this.replaced.push(role);
    this.replacedWhy = message;
    this.hooks.notice(message);
  }

  /** The learned policies arrived (the juggler restarts on them if asked for) or failed to. */
  policiesLoaded(result: LoadResult): void {
    this.policiesLoading = false;
    if (result.ok) {
      this.learned = result.controller;
      this.learnedProblem = null;
      if (this.settings.controller === 'learned') this.restart();
    } else {
      this.learnedProblem = result.message;
      this.hooks.notice(`${result.message} The app keeps working with the reference controller.`);
    }
  }
}
