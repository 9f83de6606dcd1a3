// The pattern library panel (index.html, under the examples): a search field over
// patternLibrary.ts and its matches as links in the app's URL format. Text goes in by textContent.
import { byId } from '../widgets/dom';
import {
  LIBRARY_CATEGORIES,
  libraryLimitation,
  libraryLink,
  PATTERN_LIBRARY,
  searchLibrary,
  type LibraryPattern,
} from './patternLibrary';

/** Most matches listed at once; the count says when there are more. */
export const MAX_LISTED = 40;

const LABELS = new Map(LIBRARY_CATEGORIES.map((c) => [c.id, c.label]));

function item(entry: LibraryPattern): HTMLLIElement {
  const li = document.createElement('li');
  const link = document.createElement('a');
  link.href = libraryLink(entry);
  link.textContent = entry.name;
  const code = document.createElement('code');
  code.textContent = entry.pattern;
  const about = document.createElement('span');
  about.className = 'muted';
  const limitation = libraryLimitation(entry);
  about.textContent = `${LABELS.get(entry.category)}. ${entry.description}${
    limitation ? ` Not juggled here (${limitation}).` : ''
  }`;
  li.append(link, ' ', code, ' ', about);
  return li;
}

/** Wires #library-search to #library-results and #library-count. */
export function bindLibraryPanel(): void {
  const input = byId<HTMLInputElement>('library-search');
  const list = byId('library-results');
  const count = byId('library-count');
  const show = () => {
    const found = searchLibrary(input.value);
    list.replaceChildren(...found.slice(0, MAX_LISTED).map(item));
    const total = PATTERN_LIBRARY.length;
    count.textContent =
      found.length === 0
        ? `No pattern of the ${total} matches.`
        : found.length > MAX_LISTED
          ? `${found.length} of ${total} patterns match; the first ${MAX_LISTED} are listed.`
          : `${found.length} of ${total} patterns match.`;
  };
  input.addEventListener('input', show);
  show();
}
