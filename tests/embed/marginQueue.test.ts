// The page's margin runs take turns (src/embed/marginQueue.ts): 24 elements start one worker at a
// time, the next when one ends; a run cancelled while waiting never starts and says 'cancelled'.
import { describe, expect, it } from 'vitest';
import { MarginQueue } from '../../src/embed/marginQueue';
import type { FeasibilityOutcome, FeasibilityRun } from '../../src/ui/runtime/feasibilityPool';

function fakeRun(): FeasibilityRun & { end(o: FeasibilityOutcome): void; cancelled: boolean } {
  let end: (o: FeasibilityOutcome) => void = () => {};
  const run = {
    result: new Promise<FeasibilityOutcome>((ok) => (end = ok)),
    cancelled: false,
    cancel() {
      run.cancelled = true;
      end({ kind: 'cancelled' });
    },
    end: (o: FeasibilityOutcome) => end(o),
  };
  return run;
}

describe('MarginQueue', () => {
  it('starts one run at a time, the next when one ends', async () => {
    const queue = new MarginQueue(1);
    const started: ReturnType<typeof fakeRun>[] = [];
    const runs = Array.from({ length: 24 }, () =>
      queue.run(() => {
        const r = fakeRun();
        started.push(r);
        return r;
      }),
    );
    expect(started).toHaveLength(1);
    expect(queue.queued).toBe(23);
    started[0].end({ kind: 'failed', message: 'x' });
    await expect(runs[0].result).resolves.toEqual({ kind: 'failed', message: 'x' });
    expect(started).toHaveLength(2);
  });

  it('a run cancelled while waiting never starts; one cancelled while running frees its slot', async () => {
    const queue = new MarginQueue(1);
    const started: ReturnType<typeof fakeRun>[] = [];
    const start = () => {
      const r = fakeRun();
      started.push(r);
      return r;
    };
    const first = queue.run(start);
    const second = queue.run(start);
    const third = queue.run(start);
    second.cancel();
    await expect(second.result).resolves.toEqual({ kind: 'cancelled' });
    first.cancel();
    expect(started[0].cancelled).toBe(true);
    await first.result;
    expect(started).toHaveLength(2);
    third.cancel();
    await expect(third.result).resolves.toEqual({ kind: 'cancelled' });
    expect(queue.queued).toBe(0);
  });
});
