"""What ended episodes' final infos say about the task: the validation metrics (catch success,
height error and handover, throw release errors) and the score the best actor is chosen by."""

from __future__ import annotations

import numpy as np


def validation_metrics(task: str, ends: list[dict]) -> dict[str, float]:
    """Success (catch) or release errors (throw) of validation episodes' final infos."""
    if task == "throw":
        e = np.array([float(i.get("relativeVelocityError", np.inf)) for i in ends])
        a = np.array([float(i.get("aimedVelocityError", np.inf)) for i in ends])
        p = np.array([float(i.get("positionErrorM", np.inf)) for i in ends])
        # By how much the ball misses the catch point at the catch time, m (throw env info).
        m = np.array([float(i["landingMissM"]) for i in ends if "landingMissM" in i])
        return {
            "relative_velocity_error": float(np.mean(e)),
            "aimed_velocity_error": float(np.mean(a)),
            "position_error_m": float(np.mean(p)),
            "landing_miss_m": float(np.mean(m)) if m.size else float("nan"),
            # The juggler needs the ball on the catch point: aimed from where it was released.
            "score": -float(np.mean(a)),
        }
    if task == "catch":
        caught = np.array([bool(i.get("caught", False)) for i in ends])
        h = [float(i["catchHeightErrorM"]) for i in ends if "catchHeightErrorM" in i]
        # How far the catches end from the throw env's starts (catch-v3, src/env/handover.ts).
        d = np.array([float(i["handoverDistance"]) for i in ends if "handoverDistance" in i])
        c = [float(i["handoverCost"]) for i in ends if "handoverCost" in i]
        cost = float(np.mean(c)) if c else 1.0
        return {
            "success": float(np.mean(caught)),
            "catch_height_error_m": float(np.mean(h)) if h else float("nan"),
            "handover_distance": float(np.mean(d)) if d.size else float("nan"),
            "handover_inside": float(np.mean(d == 0)) if d.size else float("nan"),
            # A whole handover cost (1) weighs as 1 % of success: catching comes first.
            "score": float(np.mean(caught)) - 0.1 * (float(np.mean(h)) if h else 1.0) - 0.01 * cost,
        }
    ok = np.array([bool(i.get("success", False)) for i in ends])
    return {"success": float(np.mean(ok)), "score": float(np.mean(ok))}
