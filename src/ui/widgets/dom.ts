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

/** Notices kept on the page; older ones go. */
const MAX_NOTICES = 5;

/** A sentence for the user in #notices, with a button to dismiss it. */
export function showNotice(message: string): void {
  const box = byId('notices');
  const item = document.createElement('p');
  item.className = 'notice';
  item.textContent = message;
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = 'Dismiss';
  close.setAttribute('aria-label', 'Dismiss this message');
  close.addEventListener('click', () => item.remove());
  item.appendChild(close);
  box.appendChild(item);
  while (box.childElementCount > MAX_NOTICES) box.firstElementChild?.remove();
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
