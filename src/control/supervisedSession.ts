// The session entry points get: the director, with its policies under supervision
// (supervisedPolicy.ts). A policy replaced by the reference controller shows up as a 'notice'
// event among the drained events, and in policyNotices() for reports.
import { Director, type DirectorConfig } from './director/director';
import type { SessionEvent } from './session';
import type { PolicyNotice, PolicySupervisor } from './supervisedPolicy';

export class SupervisedDirector extends Director {
  constructor(
    config: DirectorConfig,
    private readonly supervisor: PolicySupervisor,
  ) {
    super(config);
  }

  /** The director's events, then a 'notice' for each policy replaced since the last drain. */
  override drainEvents(): SessionEvent[] {
    const events = super.drainEvents();
    for (const n of this.supervisor.drainNew())
      events.push({ timeS: n.timeS, kind: 'notice', role: n.role, message: n.message });
    return events;
  }

  /** Every policy replaced in this session, oldest first (empty while all work). */
  policyNotices(): readonly PolicyNotice[] {
    return this.supervisor.notices();
  }
}
