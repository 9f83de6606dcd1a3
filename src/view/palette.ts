// The colours and trail length both front views draw with (the three.js view and the flat Canvas
// 2D fallback), defined once so that an element that falls back looks like the one beside it.

/** Points kept per trail (about 0.5 s at 60 frames a second). */
export const TRAIL_POINTS = 32;
export const BACKGROUND = 0xf4f1ea;
export const BODY_COLOUR = 0x5b6473;
export const DROPPED_COLOUR = 0x9a9a9a;
/** A ball whose colour the palette of ball colours does not give. */
export const FALLBACK_BALL_COLOUR = 0xd94f30;

/** A colour as a CSS hex string, for Canvas 2D. */
export function css(colour: number): string {
  return `#${colour.toString(16).padStart(6, '0')}`;
}
