// Which of a pattern's notation issues the page and the element show. When the throws' average is
// not a whole number, every landing clash follows from it: `532` got three sentences (a missing
// landing, the average, a collision) where one explains it. That one stays, with the nearest sums
// that would make a pattern, and the clashes go. Otherwise the issues are shown as they are.
import type { SiteswapIssue } from '../../siteswap/types';

/** Issues that the average being off already explains. */
const CONSEQUENCES_OF_AVERAGE: ReadonlySet<string> = new Set([
  'landing-missing',
  'landing-collision',
]);

/** The issues worth showing, the explaining one first. */
export function explainingIssues(issues: readonly SiteswapIssue[]): SiteswapIssue[] {
  const average = issues.find((i) => i.code === 'average-not-integer');
  if (!average) return [...issues];
  const sum = Number(average.data.sum);
  const period = Number(average.data.period);
  let message = average.message;
  if (Number.isInteger(sum) && Number.isInteger(period) && period > 0) {
    const lower = sum - (sum % period);
    const upper = lower + period;
    const change = (to: number): string =>
      `${to < sum ? 'lower' : 'raise'} it by ${Math.abs(to - sum)} (to ${to})`;
    message += `: ${change(lower)} or ${change(upper)}, so every ball has a beat to land on`;
  }
  return [
    { ...average, message },
    ...issues.filter((i) => i !== average && !CONSEQUENCES_OF_AVERAGE.has(i.code)),
  ];
}
