// Messages between the page's feasibility pool (feasibilityPool.ts) and its workers
// (feasibilityWorker.ts): an init naming the controller, then jobs of one report; progress in
// simulated-second budget units, each job's result, or what went wrong.
import type {
  FeasibilityJob,
  FeasibilityJobResult,
  FeasibilitySettings,
} from '../../control/feasibilityReport';
import type { SessionOptions } from '../../control/session';
import type { ControllerKind } from './jugglerFactory';

export type FeasibilityWorkerRequest =
  | {
      type: 'init';
      controller: ControllerKind;
      /** Absolute URL of the policies folder, ending in "/" (a worker's relative URLs differ). */
      policiesBase: string;
      /** The folder has the app build's manifest.json (a docs site's copy has not). */
      hasManifest: boolean;
      /** onnxruntime-web's wasm folder as the page resolved it (undefined: where it looks itself). */
      wasmPaths: string | undefined;
    }
  | {
      type: 'job';
      id: number;
      pattern: string;
      options: SessionOptions;
      settings: FeasibilitySettings;
      job: FeasibilityJob;
    };

export type FeasibilityWorkerReply =
  /** Policies loaded; `controller` is what runs the jobs, `notice` why it is not the one asked. */
  | { type: 'ready'; controller: ControllerKind; notice: string | null }
  | { type: 'progress'; id: number; budgetS: number }
  | { type: 'result'; id: number; result: FeasibilityJobResult }
  | { type: 'failed'; id: number; message: string };
