// The export form's checks and the clip plan (src/ui/export/exportSettings.ts): good values give the plan,
// each silly value gives one sentence naming the field, and the frame schedule covers the clip.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_EXPORT_FORM,
  exportFileName,
  gifDelaysCs,
  planExport,
  savedClipSentence,
  stepOfFrame,
  type ExportFormValues,
} from '../../src/ui/export/exportSettings';

const form = (over: Partial<ExportFormValues>): ExportFormValues => ({
  ...DEFAULT_EXPORT_FORM,
  ...over,
});

describe('planExport', () => {
  it('plans the default clip: 480×360, 4 s at 25 frames a second', () => {
    expect(planExport('gif', DEFAULT_EXPORT_FORM)).toEqual({
      ok: true,
      plan: { widthPx: 480, heightPx: 360, fps: 25, frames: 100 },
    });
    expect(planExport('video', form({ seconds: ' 1.5 ', fps: '60' }))).toMatchObject({
      ok: true,
      plan: { frames: 90, fps: 60 },
    });
  });

  it('a PNG needs only the size (duration and frame rate are not read)', () => {
    expect(planExport('png', form({ seconds: 'x', fps: '' }))).toEqual({
      ok: true,
      plan: { widthPx: 480, heightPx: 360, fps: 1, frames: 1 },
    });
  });

  it.each([
    [
      { width: '99999' },
      /^Width must be an even whole number of pixels from 64 to 1920; 99999 is out of range\.$/,
    ],
    [{ width: '' }, /^Width must be .*; got nothing\.$/],
    [{ width: '12px' }, /^Width must be .*; got “12px”\.$/],
    [{ width: '640.5' }, /^Width must be /],
    [{ width: '-480' }, /^Width must be .* out of range/],
    [{ height: '361' }, /^Height must be .*; 361 is odd\.$/],
    [{ height: '1e999' }, /^Height must be /],
    [{ seconds: '0' }, /^Duration must be a number of seconds from 0\.1 to 30; got “0”\.$/],
    [{ seconds: '3600' }, /^Duration must be /],
    [{ seconds: 'NaN' }, /^Duration must be /],
    [
      { fps: '0' },
      /^Frame rate must be a whole number of frames a second from 1 to 50; got “0”\.$/,
    ],
    [{ fps: '24.5' }, /^Frame rate must be /],
    [{ fps: '60' }, /^A GIF plays at most 50 frames a second .*; got 60\.$/],
  ])('gif %o → one sentence', (over, message) => {
    const r = planExport('gif', form(over));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(message);
  });

  it('a video may run at 60 frames a second, not at 61', () => {
    expect(planExport('video', form({ fps: '60' })).ok).toBe(true);
    const r = planExport('video', form({ fps: '61' }));
    expect(r.ok || r.message).toBe(
      'Frame rate must be a whole number of frames a second from 1 to 60; got “61”.',
    );
  });
});

describe('the frame schedule', () => {
  it.each([10, 20, 24, 25, 30, 50])(
    'at %i fps the GIF delays add up to the simulated time, each frame 10 ms steps apart',
    (fps) => {
      const plan = { widthPx: 64, heightPx: 64, fps, frames: fps * 3 };
      const delays = gifDelaysCs(plan);
      expect(delays).toHaveLength(plan.frames);
      expect(delays.reduce((a, b) => a + b, 0)).toBe(stepOfFrame(plan.frames, fps));
      expect(stepOfFrame(plan.frames, fps)).toBe(300);
      expect(Math.min(...delays)).toBeGreaterThanOrEqual(2);
      expect(stepOfFrame(0, fps)).toBe(0);
    },
  );
});

describe('exportFileName', () => {
  it('keeps the notation readable and drops what a file system dislikes', () => {
    const plan = { widthPx: 480, heightPx: 360, fps: 25, frames: 100 };
    expect(exportFileName('(4,2x)*', plan, 'gif')).toBe('cascade-(4,2x)-480x360-100f.gif');
    expect(exportFileName('../../etc/passwd', plan, 'webm')).toBe(
      'cascade-etcpasswd-480x360-100f.webm',
    );
    expect(exportFileName('531', plan, 'png')).toBe('cascade-531-480x360.png');
    expect(exportFileName('/:?', plan, 'png')).toBe('cascade-pattern-480x360.png');
  });
});

describe('savedClipSentence', () => {
  it('counts frames in words: "1 frame", "2 frames"', () => {
    const one = planExport('gif', { width: '64', height: '64', seconds: '0.1', fps: '10' });
    if (!one.ok) throw new Error(one.message);
    expect(one.plan.frames).toBe(1);
    expect(savedClipSentence('a.gif', one.plan, 3000)).toBe(
      'Saved a.gif (1 frame at 10 per second, 3 KB).',
    );
    const plan = { widthPx: 64, heightPx: 64, fps: 25, frames: 2 };
    expect(savedClipSentence('b.webm', plan, 2 * 1024 * 1024, 'VP9')).toBe(
      'Saved b.webm (2 frames at 25 per second, VP9, 2.0 MB).',
    );
  });
});
