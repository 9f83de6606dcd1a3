// The page's learned policies: loaded at start behind the progress box (#policy-loading), and the
// badge that says which controller drives the juggler and, when it is not the one asked for, why.
import type { PolicyRole } from '../../control/policy';
import type { ControllerKind } from '../runtime/jugglerFactory';
import { byId } from '../widgets/dom';
import {
  loadLearnedController,
  type LoadResult,
  type PolicyProgress,
} from '../runtime/policyLoader';
import type { ControllerChoice } from '../runtime/urlState';

/** Loads `policies/` with the progress box shown meanwhile. */
export async function loadWithProgress(): Promise<LoadResult> {
  const box = byId('policy-loading');
  const bar = byId<HTMLProgressElement>('policy-progress');
  const text = byId('policy-progress-text');
  box.hidden = false;
  const onProgress = (p: PolicyProgress): void => {
    bar.value = p.fraction;
    text.textContent = p.label;
  };
  const result = await loadLearnedController('policies/', onProgress);
  box.hidden = true;
  return result;
}

export interface ControllerState {
  /** The controller driving the juggler. */
  active: ControllerKind;
  /** The one the settings ask for. */
  wanted: ControllerChoice;
  /** Why the learned policies are unavailable, once known. */
  problem: string | null;
  /** True until the learned policies have loaded or failed to. */
  loading: boolean;
  /** Roles whose learned policy failed while juggling; the reference controller does them now. */
  replaced: PolicyRole[];
  /** The latest such failure's message. */
  replacedWhy: string | null;
}

/** What the badge says: its text, its data-controller and its title (the reason, if any). */
export function controllerBadge(state: ControllerState): {
  text: string;
  controller: ControllerKind;
  title: string;
} {
  if (state.active === 'learned' && state.replaced.length > 0) {
    const all = state.replaced.length === 2;
    return {
      text: all
        ? 'reference controller (learned policies failed)'
        : `learned policies, reference ${state.replaced[0]} (the learned ${state.replaced[0]} failed)`,
      controller: all ? 'reference' : 'learned',
      title: state.replacedWhy ?? '',
    };
  }
  const title = state.problem ?? '';
  if (state.active === 'learned') return { text: 'learned policies', controller: 'learned', title };
  if (state.wanted === 'learned' && state.problem)
    return {
      text: 'reference controller (learned policies unavailable)',
      controller: 'reference',
      title,
    };
  if (state.wanted === 'learned')
    return { text: 'reference controller (loading learned…)', controller: 'reference', title };
  return { text: 'reference controller', controller: 'reference', title };
}

export function showControllerBadge(state: ControllerState): void {
  const badge = byId('controller-badge');
  const shown = controllerBadge(state);
  badge.dataset.controller = shown.controller;
  badge.dataset.replaced = state.replaced.join(' ');
  badge.textContent = shown.text;
  badge.title = shown.title;
  // Tests wait on this: once false, no policy arrival will restart the juggler.
  badge.dataset.loading = String(state.loading);
}
