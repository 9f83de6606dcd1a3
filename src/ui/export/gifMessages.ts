// Messages between the page (exportGif.ts) and the GIF worker (gifWorker.ts).

export type GifRequest =
  | { type: 'start'; width: number; height: number }
  /** One frame's RGBA bytes (transferred) and how long it shows, hundredths of a second. */
  | { type: 'frame'; rgba: ArrayBuffer; delayCs: number }
  | { type: 'finish' };

export type GifReply =
  /** Frames compressed so far. */
  | { type: 'encoded'; frames: number }
  | { type: 'done'; bytes: Uint8Array }
  | { type: 'error'; message: string };
