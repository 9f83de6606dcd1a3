// Tearing a juggler's view down releases its WebGL context (src/view/jugglerView.ts), so a page
// that restarts jugglers (every attribute change of <cascade-juggler>) does not pile contexts up.
// No browser: a fake renderer counts the calls, and a fake canvas takes the orbit controls'
// listeners.
import { afterEach, describe, expect, it, vi } from 'vitest';
import type * as THREE from 'three';
import { JugglerRunner } from '../../src/ui/runtime/jugglerRunner';
import { JugglerView } from '../../src/view/jugglerView';

function fakeCanvas(): HTMLCanvasElement {
  const listeners = new Map<string, number>();
  const target = {
    addEventListener: (type: string) => listeners.set(type, (listeners.get(type) ?? 0) + 1),
    removeEventListener: (type: string) => listeners.set(type, (listeners.get(type) ?? 1) - 1),
  };
  const canvas = {
    ...target,
    style: {},
    tabIndex: -1,
    clientWidth: 480,
    clientHeight: 360,
    ownerDocument: { ...target },
    getRootNode: () => canvas.ownerDocument,
    listeners,
  };
  return canvas as unknown as HTMLCanvasElement;
}

function fakeRenderer() {
  const calls: string[] = [];
  const renderer = {
    setPixelRatio: () => {},
    setSize: () => {},
    render: () => {},
    dispose: () => calls.push('dispose'),
    forceContextLoss: () => calls.push('forceContextLoss'),
  };
  return { calls, make: () => renderer as unknown as THREE.WebGLRenderer };
}

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('juggler view teardown', () => {
  it('disposes the renderer and loses its WebGL context', () => {
    const r = fakeRenderer();
    const view = new JugglerView(fakeCanvas(), { mode: '2d', trails: false, renderer: r.make });
    expect(r.calls).toEqual([]);
    view.dispose();
    expect(r.calls).toEqual(['dispose', 'forceContextLoss']);
  });

  it('is what a runner does when it is disposed (a restart of the element)', () => {
    vi.stubGlobal('cancelAnimationFrame', () => {});
    const contexts: ReturnType<typeof fakeRenderer>[] = [];
    const runners: JugglerRunner[] = [];
    // Three restarts, each on a fresh canvas and renderer, as <cascade-juggler> does.
    for (let k = 0; k < 3; k++) {
      runners.at(-1)?.dispose();
      const r = fakeRenderer();
      contexts.push(r);
      runners.push(
        new JugglerRunner(fakeCanvas(), {
          mode: '2d',
          trails: false,
          speed: 1,
          colours: () => [],
          renderer: r.make,
        }),
      );
    }
    const live = contexts.filter((c) => !c.calls.includes('forceContextLoss'));
    expect(live).toEqual([contexts[2]]);
  });
});
