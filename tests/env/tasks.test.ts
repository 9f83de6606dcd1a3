// Task distributions: the throw's wind-aimed wanted velocities (throwWindProbability) and that the
// default distribution draws the same episodes as before the field existed.
import { describe, expect, it } from 'vitest';
import {
  armPointInWorld,
  resolveTaskDistribution,
  sampleThrowTask,
  validateTaskDistribution,
} from '../../src/env/tasks';
import { ballisticVelocity } from '../../src/sim/ballistics';
import { mulberry32 } from '../../src/sim/random';
import { defaultJugglerDef } from '../../src/sim';

const def = defaultJugglerDef();

function draw(task: Parameters<typeof resolveTaskDistribution>[0], n: number) {
  const rng = mulberry32(5);
  const t = resolveTaskDistribution(task);
  return Array.from({ length: n }, () => sampleThrowTask(rng, def, t));
}

describe('throw tasks aimed into a wind', () => {
  it('aim the wanted velocity into a wind within ±maxWindMps2 when enabled', () => {
    const tasks = draw({ throwWindProbability: 1, maxWindMps2: 3 }, 200);
    for (const task of tasks) {
      expect(Math.abs(task.windMps2)).toBeLessThanOrEqual(3);
      const from = armPointInWorld(def, 0, def.throwPoint);
      const to = armPointInWorld(def, task.toArm, def.catchPoint);
      const still = ballisticVelocity(
        from.x,
        from.y,
        to.x,
        to.y,
        task.rhythm.airTimeS,
        def.gravityMps2,
      );
      // Against the wind: the ball will drift by w·T²/2, so it leaves that much the other way.
      expect(task.wantedVx - still.vx).toBeCloseTo(-0.5 * task.windMps2 * task.rhythm.airTimeS, 9);
      expect(task.wantedVy).toBeCloseTo(still.vy, 9);
    }
    expect(Math.max(...tasks.map((t) => Math.abs(t.windMps2)))).toBeGreaterThan(2.5);
  });

  it('draw no wind, and the very same episodes, by default', () => {
    const byDefault = draw({}, 100);
    expect(byDefault.every((t) => t.windMps2 === 0)).toBe(true);
    // Enabling it changes the episodes (so the comparison below could fail).
    expect(draw({ throwWindProbability: 0.5 }, 100)).not.toEqual(byDefault);
    expect(draw({ throwWindProbability: 0 }, 100)).toEqual(byDefault);
  });

  it('refuses a probability outside [0, 1]', () => {
    const t = resolveTaskDistribution({ throwWindProbability: 1.5 });
    expect(validateTaskDistribution(t)).toContain(
      'task.throwWindProbability must be in [0, 1], got 1.5',
    );
  });
});
