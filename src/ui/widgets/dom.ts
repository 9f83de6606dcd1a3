// The page's small DOM helpers: its elements by id (index.html's markup), notices and copying.
// Text only ever goes in through textContent.

export function byId<T extends HTMLElement>(id: string): T {
  const node = document.getElementById(id);
  if (!node) throw new Error(`page markup lacks #${id}`);
  return node as T;
}

export function svgById(id: string): SVGSVGElement {
  const node = document.getElementById(id);
  if (!(node instanceof SVGSVGElement)) throw new Error(`page markup lacks the <svg id="${id}">`);
  return node;
}

/**
 * A sentence for the user in #notices, with a button to dismiss it. Every notice stays until
 * dismissed (none is pushed out by later ones); the same sentence again is not repeated but
 * moved to the end with its count ("×3"). The box scrolls when it holds many (app.css).
 */
export function showNotice(message: string): void {
  const box = byId('notices');
  for (const old of box.querySelectorAll<HTMLElement>('.notice'))
    if (old.dataset.message === message) {
      const count = Number(old.dataset.count ?? '1') + 1;
      old.dataset.count = String(count);
      const times = old.querySelector('.notice-count');
      if (times) times.textContent = ` (×${count})`;
      box.appendChild(old);
      return;
    }
  const item = document.createElement('p');
  item.className = 'notice';
  item.dataset.message = message;
  const text = document.createElement('span');
  text.textContent = message;
  const times = document.createElement('span');
  times.className = 'notice-count';
  text.appendChild(times);
  item.appendChild(text);
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = 'Dismiss';
  close.setAttribute('aria-label', 'Dismiss this message');
  close.addEventListener('click', () => item.remove());
  item.appendChild(close);
  box.appendChild(item);
}

/** Copies `text` to the clipboard and says in #`statusId` whether that worked. */
export async function copyText(text: string, statusId: string): Promise<void> {
  const status = byId(statusId);
  try {
    await navigator.clipboard.writeText(text);
    status.textContent = 'Copied.';
  } catch {
    status.textContent = 'Copy failed: select the text and copy it by hand.';
  }
}
