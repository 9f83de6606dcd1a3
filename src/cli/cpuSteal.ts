// How much CPU time the host took from this virtual machine during a measurement ("steal" in
// /proc/stat): benchmarks report it so a slow figure can be told apart from slow code. Linux only.
import { readFileSync } from 'node:fs';

export interface CpuTimes {
  steal: number;
  total: number;
}

/** The machine's summed CPU counters now, or null where /proc/stat is not readable. */
export function readCpuTimes(): CpuTimes | null {
  let text: string;
  try {
    text = readFileSync('/proc/stat', 'utf8');
  } catch {
    return null;
  }
  const line = text.split('\n').find((l) => l.startsWith('cpu '));
  if (!line) return null;
  // user nice system idle iowait irq softirq steal guest guest_nice (jiffies)
  const f = line.trim().split(/\s+/).slice(1).map(Number);
  if (f.length < 8 || f.some((x) => !Number.isFinite(x))) return null;
  const total = f.slice(0, 8).reduce((a, b) => a + b, 0);
  return { steal: f[7], total };
}

/** Percent of all CPU time between two readings that the host stole; null if unknown. */
export function stealPercent(before: CpuTimes | null, after: CpuTimes | null): number | null {
  if (!before || !after) return null;
  const total = after.total - before.total;
  return total > 0 ? (100 * (after.steal - before.steal)) / total : null;
}
