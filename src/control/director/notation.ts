// The director's notation services over the siteswap library: parsing with readable messages,
// the thesis's timing (eq. 2.1) for the session's hand period and dwell ratio, basic patterns.
import { canWriteThrowValue, parseSiteswap, throwTiming, throwValueChar } from '../../siteswap';
import type { Pattern } from '../../siteswap/types';
import type { DirectorNotation } from './director';
import { directorTransition } from './transition';
import { invalidNotationReasons } from '../verdict';

export interface TimingSettings {
  handPeriodS: number;
  dwellRatio: number;
}

export function createDirectorNotation(settings: TimingSettings): DirectorNotation {
  const cache = new Map<number, { flightTimeS: number; dwellS: number }>();
  return {
    parse(text) {
      const r = parseSiteswap(text);
      if (r.ok) return { ok: true, pattern: r.value };
      return { ok: false, message: invalidNotationReasons(text, r.issues).join('; ') };
    },
    timing(value) {
      let t = cache.get(value);
      if (!t) {
        const { flightTimeS, dwellS } = throwTiming(value, settings);
        t = { flightTimeS, dwellS };
        cache.set(value, t);
      }
      return t;
    },
    transition: directorTransition,
    basic(balls) {
      // 33 has no character of its own (its letter is the cross mark x).
      if (balls < 1 || !canWriteThrowValue(balls)) return null;
      const r = parseSiteswap(throwValueChar(balls));
      return r.ok ? (r.value as Pattern) : null;
    },
  };
}
