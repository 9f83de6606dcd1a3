// <cascade-juggler pattern="531" view="2d"> custom element for docs sites: a canvas in a shadow
// root running the juggler. Attributes: pattern, view (2d|3d), period (s), dwell, wind (m/s²),
// noise (execution noise, × the human default; default 1), seed, speed, trails, controller
// (learned|reference) and policies (URL of a folder with catch/throw .onnx).
// A second badge shows the pattern's robustness margin against execution noise ("1.3×").
import type { AppSettings } from '../ui/runtime/urlState';
import { elementBadge, elementSettings, SETTING_ATTRIBUTES } from './elementState';
import { MiniJuggler } from './miniJuggler';

const SHADOW_CSS = `
:host { display: inline-block; position: relative; width: 480px; height: 360px; }
canvas { display: block; width: 100%; height: 100%; }
.badge { position: absolute; right: 6px; bottom: 6px; font: 11px system-ui, sans-serif;
  padding: 1px 6px; border-radius: 8px; background: rgba(255,255,255,.8); color: #5b6473; }
.margin { position: absolute; left: 6px; bottom: 6px; font: 11px system-ui, sans-serif;
  padding: 1px 6px; border-radius: 8px; background: rgba(255,255,255,.8); color: #5b6473; }
.margin:empty { display: none; }
.notice { position: absolute; left: 6px; top: 6px; right: 6px; margin: 0; font: 12px system-ui, sans-serif;
  background: #fff4e5; border-left: 3px solid #e0a21b; padding: 3px 6px; }
.notice:empty { display: none; }
`;

export class CascadeJugglerElement extends HTMLElement {
  static observedAttributes = [...SETTING_ATTRIBUTES, 'policies'];
  private juggler: MiniJuggler | null = null;
  private canvas: HTMLCanvasElement;
  private readonly badge: HTMLElement;
  private readonly marginBadge: HTMLElement;
  private readonly noticeBox: HTMLElement;
  private restartQueued = false;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = SHADOW_CSS;
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('role', 'img');
    this.badge = document.createElement('span');
    this.badge.className = 'badge';
    this.marginBadge = document.createElement('span');
    this.marginBadge.className = 'margin';
    this.noticeBox = document.createElement('p');
    this.noticeBox.className = 'notice';
    this.noticeBox.setAttribute('role', 'status');
    root.append(style, this.canvas, this.badge, this.marginBadge, this.noticeBox);
  }

  /**
   * Settings from the attributes, checked by the same rules as the app's URL; the learned
   * controller when `policies` names a folder (unless `controller` says otherwise).
   */
  settings(): { settings: AppSettings; notices: string[] } {
    return elementSettings((name) => this.getAttribute(name));
  }

  connectedCallback(): void {
    this.restart();
  }

  disconnectedCallback(): void {
    this.juggler?.dispose();
    this.juggler = null;
  }

  attributeChangedCallback(): void {
    if (!this.isConnected || this.restartQueued) return;
    // Coalesce several attribute changes made together into one restart.
    this.restartQueued = true;
    queueMicrotask(() => {
      this.restartQueued = false;
      if (this.isConnected) this.restart();
    });
  }

  /** Frames drawn so far (for tests and curious pages). */
  get frames(): number {
    return this.juggler?.runner.frames ?? 0;
  }

  private restart(): void {
    this.juggler?.dispose();
    this.noticeBox.textContent = '';
    const { settings, notices } = this.settings();
    if (notices.length) this.noticeBox.textContent = notices.join(' ');
    const policies = this.getAttribute('policies');
    const base = policies === null ? null : policies.endsWith('/') ? policies : `${policies}/`;
    // A fresh canvas per start, so no WebGL state carries over from the previous juggler.
    const canvas = this.canvas.cloneNode() as HTMLCanvasElement;
    this.canvas.replaceWith(canvas);
    this.canvas = canvas;
    this.juggler = new MiniJuggler(
      canvas,
      settings,
      {
        notice: (m) => {
          this.noticeBox.textContent = `${this.noticeBox.textContent ?? ''} ${m}`.trim();
        },
        controller: (kind, detail, loading, replaced) => {
          this.badge.textContent = elementBadge(kind, replaced);
          this.badge.title = detail;
          this.badge.dataset.loading = String(loading);
        },
        margin: (short, words) => {
          this.marginBadge.textContent = short === '' ? '' : `noise margin ${short}`;
          this.marginBadge.title = words;
        },
      },
      base,
      false,
    );
    canvas.setAttribute('aria-label', `Juggler performing ${this.juggler.pattern}`);
  }
}

if (typeof customElements !== 'undefined' && !customElements.get('cascade-juggler')) {
  customElements.define('cascade-juggler', CascadeJugglerElement);
}
