// The GIF encoder's worker: frames arrive as RGBA bytes, gifenc quantises each to its own
// 256-colour palette and compresses it here, off the page's thread. Protocol: gifMessages.ts.
import { applyPalette, GIFEncoder, quantize, type GifEncoder } from 'gifenc';
import type { GifReply, GifRequest } from './gifMessages';

/** The parts of a dedicated worker's global scope used here (the DOM lib types `self` as Window). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<GifRequest>) => void) | null;
  postMessage(message: GifReply, transfer?: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;
let encoder: GifEncoder | null = null;
let width = 0;
let height = 0;
let written = 0;

function handle(request: GifRequest): void {
  if (request.type === 'start') {
    encoder = GIFEncoder();
    width = request.width;
    height = request.height;
    written = 0;
    return;
  }
  if (!encoder) throw new Error('the GIF worker got a frame before its start');
  if (request.type === 'frame') {
    const rgba = new Uint8Array(request.rgba);
    if (rgba.length !== width * height * 4)
      throw new Error(`frame ${written} has ${rgba.length} bytes, not ${width}×${height}×4`);
    const palette = quantize(rgba, 256);
    const index = applyPalette(rgba, palette);
    // repeat 0: loop for ever; gifenc takes the delay in milliseconds and stores hundredths.
    encoder.writeFrame(index, width, height, { palette, delay: request.delayCs * 10, repeat: 0 });
    scope.postMessage({ type: 'encoded', frames: ++written });
    return;
  }
  encoder.finish();
  const bytes = encoder.bytes();
  encoder = null;
  scope.postMessage({ type: 'done', bytes }, [bytes.buffer]);
}

scope.onmessage = (event) => {
  try {
    handle(event.data);
  } catch (e) {
    scope.postMessage({ type: 'error', message: e instanceof Error ? e.message : String(e) });
  }
};
