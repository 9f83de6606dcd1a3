// Example patterns offered in the app: cascades, fountains, classic siteswaps, sync and excited ones.

export interface ExamplePattern {
  pattern: string;
  name: string;
}

export const EXAMPLE_PATTERNS: readonly ExamplePattern[] = [
  { pattern: '3', name: '3-ball cascade' },
  { pattern: '4', name: '4-ball fountain' },
  { pattern: '5', name: '5-ball cascade' },
  { pattern: '441', name: 'three balls, 441' },
  { pattern: '531', name: 'three balls, 531' },
  { pattern: '423', name: 'three balls, 423 (windmill-like)' },
  { pattern: '53', name: 'four balls, 53' },
  { pattern: '744', name: 'five balls, 744' },
  { pattern: '97531', name: 'five balls, 97531 (snake)' },
  { pattern: '(4,4)', name: 'sync 4-ball fountain' },
  { pattern: '(4,2x)*', name: 'sync box, 3 balls' },
  { pattern: '(6x,4)*', name: 'sync 5 balls' },
  { pattern: '51', name: '3-ball shower' },
  { pattern: '24[54]', name: 'multiplex (not possible for this body)' },
  { pattern: '6', name: '6-ball fountain' },
  { pattern: '7', name: '7-ball cascade (beyond the thesis’s body)' },
];
