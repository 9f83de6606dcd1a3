// The pattern input with live validation: the notation library's issues are underlined at their
// character span (an overlay mirrors the text) and listed with their messages. textContent only.

/** What the field needs from a notation issue (the library's issue type has at least these). */
export interface SpanIssue {
  code: string;
  start: number;
  end: number;
  message: string;
}

export class PatternField {
  private readonly input: HTMLInputElement;
  private readonly overlay: HTMLElement;
  private readonly list: HTMLElement;

  constructor(root: HTMLElement) {
    const input = root.querySelector<HTMLInputElement>('input');
    const overlay = root.querySelector<HTMLElement>('.pattern-overlay');
    const list = root.querySelector<HTMLElement>('.pattern-issues');
    if (!input || !overlay || !list) throw new Error('pattern field markup is incomplete');
    this.input = input;
    this.overlay = overlay;
    this.list = list;
    // Keep the overlay aligned when a long pattern scrolls inside the input.
    input.addEventListener('scroll', () => {
      this.overlay.scrollLeft = input.scrollLeft;
    });
  }

  get value(): string {
    return this.input.value;
  }

  set value(text: string) {
    this.input.value = text;
  }

  /** Show `issues` for the current text (empty = valid). */
  show(issues: readonly SpanIssue[]): void {
    const text = this.input.value;
    this.overlay.replaceChildren();
    this.list.replaceChildren();
    this.input.setAttribute('aria-invalid', issues.length > 0 ? 'true' : 'false');
    if (issues.length === 0) return;

    // Underline: split the text at every span edge and mark the pieces any issue covers.
    const edges = new Set<number>([0, text.length]);
    const spans = issues.map((i) => {
      const start = Math.max(0, Math.min(text.length, i.start));
      // An issue at the end of the text (e.g. "unexpected end") gets a one-character marker.
      const end = Math.max(start, Math.min(text.length, i.end));
      return { start, end };
    });
    for (const s of spans) {
      edges.add(s.start);
      edges.add(s.end);
    }
    const cuts = [...edges].sort((a, b) => a - b);
    for (let k = 0; k + 1 < cuts.length; k++) {
      const piece = text.slice(cuts[k], cuts[k + 1]);
      const covered = spans.some((s) => s.start <= cuts[k] && cuts[k + 1] <= s.end);
      const node = document.createElement(covered ? 'mark' : 'span');
      node.textContent = piece;
      if (covered) node.className = 'issue-span';
      this.overlay.appendChild(node);
    }
    if (spans.some((s) => s.start === s.end)) {
      const caret = document.createElement('mark');
      caret.className = 'issue-span issue-end';
      caret.textContent = '\u00a0';
      this.overlay.appendChild(caret);
    }

    for (const issue of issues) {
      const item = document.createElement('li');
      item.className = 'pattern-issue';
      item.dataset.code = issue.code;
      item.dataset.start = String(issue.start);
      item.dataset.end = String(issue.end);
      const where = document.createElement('span');
      where.className = 'issue-where';
      where.textContent =
        issue.end > issue.start + 1
          ? `characters ${issue.start + 1}–${issue.end}: `
          : `character ${issue.start + 1}: `;
      const message = document.createElement('span');
      message.textContent = issue.message;
      item.append(where, message);
      this.list.appendChild(item);
    }
  }
}
