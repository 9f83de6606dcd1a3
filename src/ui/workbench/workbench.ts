// The workbench under the juggler: the pattern finder, the transition planner, the state diagram
// and the analysis panel, told of each running pattern and given one way to juggle a pattern.
import './workbench.css';
import type { SessionOptions } from '../../control/session';
import type { Pattern } from '../../siteswap/types';
import { AnalysisPanel } from './analysisPanel';
import { FinderPanel } from './finderPanel';
import { PlannerPanel } from './plannerPanel';
import { StateDiagram } from './stateDiagram';

export interface WorkbenchHooks {
  /** Juggle `text` as if typed into the pattern field and entered (the director's transition). */
  juggle(text: string): void;
  /** The juggler's timing now (the finder's speed check). */
  options(): SessionOptions;
}

export class Workbench {
  private readonly planner: PlannerPanel;
  private readonly diagram = new StateDiagram();
  private readonly analysis = new AnalysisPanel();

  constructor(hooks: WorkbenchHooks) {
    new FinderPanel(hooks);
    this.planner = new PlannerPanel(hooks);
  }

  /** The pattern the juggler runs now (a fresh start, a switch, a ball added or removed). */
  running(pattern: Pattern): void {
    this.planner.running(pattern);
    this.diagram.running(pattern);
    this.analysis.running(pattern);
  }
}
