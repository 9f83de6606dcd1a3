// Entry point of index.html: styles, then the app (a failure to start shows a message on the page),
// then the service worker for offline use (offline.ts).
import '../runtime/app.css';
import { CascadeApp } from './app';
import { registerOffline } from './offline';

try {
  new CascadeApp();
} catch (e) {
  const box = document.getElementById('notices');
  const p = document.createElement('p');
  p.className = 'notice';
  p.textContent = `Cascade could not start: ${e instanceof Error ? e.message : String(e)}`;
  (box ?? document.body).appendChild(p);
}
registerOffline();
