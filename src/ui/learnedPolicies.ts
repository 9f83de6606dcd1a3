// The page's learned policies: loaded at start behind the progress box (#policy-loading), and the
// badge that says which controller drives the juggler and, when it is not the one asked for, why.
import type { ControllerKind } from './jugglerFactory';
import { byId } from './dom';
import { loadLearnedController, type LoadResult, type PolicyProgress } from './policyLoader';
import type { ControllerChoice } from './urlState';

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
}

export function showControllerBadge(state: ControllerState): void {
  const badge = byId('controller-badge');
  badge.dataset.controller = state.active;
  if (state.active === 'learned') badge.textContent = 'learned policies';
  else if (state.wanted === 'learned' && state.problem)
    badge.textContent = 'reference controller (learned policies unavailable)';
  else if (state.wanted === 'learned')
    badge.textContent = 'reference controller (loading learned…)';
  else badge.textContent = 'reference controller';
  badge.title = state.problem ?? '';
  // Tests wait on this: once false, no policy arrival will restart the juggler.
  badge.dataset.loading = String(state.loading);
}
