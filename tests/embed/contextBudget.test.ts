// The page's WebGL budget for <cascade-juggler> (src/embed/contextBudget.ts): leases up to the
// limit, none beyond (that element draws flat), given back once, and a context the browser took
// anyway holding the page below the count it evidently allows.
import { describe, expect, it } from 'vitest';
import { ContextBudget, DEFAULT_CONTEXT_BUDGET } from '../../src/embed/contextBudget';

describe('ContextBudget', () => {
  it('lends up to its limit (below Chromium’s 16) and none beyond', () => {
    expect(DEFAULT_CONTEXT_BUDGET).toBeLessThan(16);
    const budget = new ContextBudget(3);
    const leases = [budget.acquire(), budget.acquire(), budget.acquire()];
    expect(leases.every((l) => l !== null)).toBe(true);
    expect(budget.acquire()).toBeNull();
    expect(budget.inUse).toBe(3);
  });

  it('takes a lease back once, however often it is released', () => {
    const budget = new ContextBudget(2);
    const a = budget.acquire()!;
    budget.acquire();
    a.release();
    a.release();
    expect(budget.inUse).toBe(1);
    expect(budget.acquire()).not.toBeNull();
    expect(budget.acquire()).toBeNull();
  });

  it('a context the browser took lowers the limit to what the page held less one', () => {
    const budget = new ContextBudget(12);
    const leases = Array.from({ length: 8 }, () => budget.acquire()!);
    leases[0].lost();
    expect(budget.capacity).toBe(7);
    expect(budget.inUse).toBe(7);
    expect(budget.acquire()).toBeNull();
    leases[1].release();
    expect(budget.acquire()).not.toBeNull();
  });
});
