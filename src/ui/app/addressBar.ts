// The page's URL state: the address bar (and so the share link) and the iframe snippet follow the
// settings; urlState.ts writes and reads the query.
import { byId } from '../widgets/dom';
import { serializeSettings, type AppSettings } from '../runtime/urlState';

export function updateLinks(settings: AppSettings): void {
  const query = serializeSettings(settings);
  history.replaceState(null, '', `${location.pathname}${query}`);
  const embedUrl = new URL(`embed.html${query}`, location.href).href;
  const snippet = `<iframe src="${embedUrl.replace(/"/g, '&quot;')}" width="480" height="360" title="Cascade juggler" style="border:0"></iframe>`;
  byId<HTMLTextAreaElement>('embed-snippet').value = snippet;
}
