// Entry point of embed.html: the juggler from the URL's settings, a play button and a link to the
// full app; everything sized by the iframe.
import '../ui/runtime/app.css';
import { installDebugHooks, runnerHooks } from '../ui/runtime/debugHooks';
import { parseSettings, serializeSettings } from '../ui/runtime/urlState';
import { MiniJuggler } from './miniJuggler';

function notice(message: string): void {
  const box = document.getElementById('notices');
  if (!box) return;
  const p = document.createElement('p');
  p.className = 'notice';
  p.textContent = message;
  box.appendChild(p);
}

function main(): void {
  const { settings, notices } = parseSettings(location.search);
  for (const n of notices) notice(n);
  const canvas = document.getElementById('view') as HTMLCanvasElement | null;
  const badge = document.getElementById('controller-badge');
  const label = document.getElementById('embed-pattern');
  const play = document.getElementById('play');
  const full = document.getElementById('open-full') as HTMLAnchorElement | null;
  const margin = document.getElementById('embed-margin');
  if (!canvas || !badge || !label || !play || !full || !margin)
    throw new Error('embed page markup is incomplete');
  const juggler = new MiniJuggler(
    canvas,
    settings,
    {
      notice,
      controller: (kind, detail, loading, replaced) => {
        badge.dataset.controller = kind;
        badge.dataset.replaced = replaced.join(' ');
        badge.textContent =
          kind === 'reference'
            ? 'reference controller'
            : replaced.length > 0
              ? `learned (reference ${replaced[0]}: the learned one failed)`
              : 'learned';
        badge.title = detail;
        badge.dataset.loading = String(loading);
      },
      margin: (short, words) => {
        margin.textContent = short === '' ? 'margin: —' : `margin ${short}`;
        margin.title = words;
      },
    },
    'policies/',
  );
  label.textContent = juggler.pattern;
  full.href = new URL(
    `./${serializeSettings({ ...settings, pattern: juggler.pattern })}`,
    location.href,
  ).href;
  installDebugHooks(runnerHooks(juggler.runner));
  play.addEventListener('click', () => {
    const paused = !juggler.runner.isPaused();
    juggler.runner.setPaused(paused);
    play.textContent = paused ? 'Play' : 'Pause';
    play.setAttribute('aria-pressed', paused ? 'false' : 'true');
  });
}

try {
  main();
} catch (e) {
  notice(`The juggler could not start: ${e instanceof Error ? e.message : String(e)}`);
}
