"""Warm start from the scripted reference controller (src/control/reference*.ts).

The dataset (written by `npx tsx src/server/referenceDataset.ts`) holds the reference's
transitions on the same env: obs, executed action, reward, next_obs, terminated, truncated and
the reference's clean action (the label; executed actions carry DART-style noise). Before RL,
the actor is behaviour-cloned on (obs, action) by mean-squared error, its target network copied,
and the transitions are put into the replay buffer so the critic first learns the value of
juggling that works. RL (TD3/DDPG from SB3) then fine-tunes from there.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import torch as th

from .outcomes import episode_success


def read_header_and_floats(path: Path) -> tuple[dict, np.ndarray]:
    """The dataset files' layout (referenceDataset.ts, directorDataset.ts): a JSON header line,
    then raw little-endian float32 arrays."""
    raw = Path(path).read_bytes()
    newline = raw.index(b"\n")
    return json.loads(raw[:newline].decode("utf8")), np.frombuffer(raw, dtype="<f4", offset=newline + 1)


def load_dataset(path: Path) -> dict[str, np.ndarray]:
    """Reads a reference dataset: its arrays in the header's order."""
    header, floats = read_header_and_floats(path)
    n, d, a = header["transitions"], header["obsSize"], header["actionSize"]
    widths = {"obs": d, "action": a, "reward": 1, "next_obs": d, "terminated": 1, "truncated": 1, "reference_action": a}
    want = n * sum(widths.values())
    if floats.size != want:
        raise ValueError(f"{path}: {floats.size} floats after the header, expected {want} for {n} transitions")
    out, o = {}, 0
    for key, w in widths.items():
        out[key] = floats[o : o + n * w].reshape(n, w) if w > 1 else floats[o : o + n].copy()
        o += n * w
    out["header"] = header
    return out


# The throw's release step: the reference aims the joint speeds straight at the wanted velocity
# when time left <= 1.5 control steps (reference.ts, finalStepAction). Index 14 is time_left.
THROW_TIME_LEFT_INDEX = 14
RELEASE_STEP_TIME_LEFT_S = 0.015


def sample_weights(task: str, obs: np.ndarray, release_weight: float) -> np.ndarray | None:
    """Per-row weights of the imitation loss: `release_weight` on the throw's release step.

    That one step sets the release velocity, so its action must be far more precise than the
    stroke's, yet it is ~1 row in 20 (measured: a clone with the reference acting on that step
    alone throws as well as the reference: docs/RESULTS.md, "Training")."""
    if task != "throw" or release_weight == 1.0:
        return None
    return np.where(obs[:, THROW_TIME_LEFT_INDEX] <= RELEASE_STEP_TIME_LEFT_S, release_weight, 1.0).astype(np.float32)


def fit_actor(
    actor,
    obs: np.ndarray,
    labels: np.ndarray,
    *,
    epochs: int,
    lr: float,
    seed: int,
    batch_size: int = 256,
    weights: np.ndarray | None = None,
) -> float:
    """(Weighted) mean-squared-error regression of the actor on (obs, label); returns the
    held-out MSE, unweighted."""
    x = th.as_tensor(np.array(obs), dtype=th.float32)
    y = th.as_tensor(np.clip(labels, -1, 1), dtype=th.float32)
    w = None if weights is None else th.as_tensor(np.asarray(weights, dtype=np.float32))
    n = x.shape[0]
    gen = th.Generator().manual_seed(seed)
    optimizer = th.optim.Adam(actor.parameters(), lr=lr)
    held_out = max(1, n // 20)
    perm = th.randperm(n, generator=gen)
    val_idx, train_idx = perm[:held_out], perm[held_out:]
    for _ in range(epochs):
        order = train_idx[th.randperm(train_idx.numel(), generator=gen)]
        for start in range(0, order.numel(), batch_size):
            idx = order[start : start + batch_size]
            err = (actor(x[idx]) - y[idx]) ** 2
            loss = th.mean(err) if w is None else th.sum(w[idx, None] * err) / (th.sum(w[idx]) * err.shape[1])
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
    with th.no_grad():
        return float(th.mean((actor(x[val_idx]) - y[val_idx]) ** 2))


def dagger(
    model,
    task: str,
    obs: np.ndarray,
    labels: np.ndarray,
    *,
    rounds: int,
    episodes: int,
    epochs: int,
    seed: int,
    release_weight: float = 1.0,
) -> list[dict]:
    """DAgger (Ross et al. 2011): run the cloned actor, label the states it visits with the
    reference's actions (env server `reference` op), add them to the data, refit; `rounds` times.
    Returns per round the actor's own success on the episodes it ran and the data size."""
    from .env_server import EnvServer

    num_envs = 32
    out = []
    server = EnvServer(task, num_envs, seed=10_000 + seed)
    try:
        for r in range(rounds):
            current, _ = server.reset([10_000 * (seed + 1) + r * num_envs + i for i in range(num_envs)])
            visited, finished, successes = [], 0, []
            while finished < episodes:
                with th.no_grad():
                    action = model.actor(th.as_tensor(current)).numpy()
                visited.append(current)
                step = server.step(action)
                for info in step.final_info.values():
                    finished += 1
                    s = episode_success(info)
                    if s is not None:
                        successes.append(s)
                current = step.obs
            new_obs = np.concatenate(visited)
            obs = np.concatenate([obs, new_obs])
            labels = np.concatenate([labels, server.reference(new_obs)])
            # Smaller steps each round: later rounds polish what the earlier ones learned.
            lr = max(1e-4, 5e-4 * 0.6**r)
            mse = fit_actor(
                model.actor,
                obs,
                labels,
                epochs=epochs,
                lr=lr,
                seed=seed + r + 1,
                weights=sample_weights(task, obs, release_weight),
            )
            out.append(
                {
                    "round": r + 1,
                    "actorSuccessRate": round(float(np.mean(successes)), 4) if successes else None,
                    "episodes": finished,
                    "transitions": int(obs.shape[0]),
                    "heldOutActionMse": round(mse, 6),
                    "learningRate": lr,
                }
            )
            print(f"dagger round {r + 1}: {out[-1]}", flush=True)
    finally:
        server.close()
    return out


def behaviour_clone(
    model,
    dataset_path: Path,
    *,
    epochs: int,
    seed: int,
    task: str,
    dagger_rounds: int = 0,
    dagger_episodes: int = 600,
    dagger_epochs: int = 6,
    prefill: bool = True,
    release_weight: float = 1.0,
) -> dict:
    """Fits model.actor to the reference actions (then DAgger rounds); fills the replay buffer
    (unless `prefill` is false). With epochs 0 and no DAgger the actor is left as it is."""
    started = time.monotonic()
    data = load_dataset(dataset_path)
    n = data["obs"].shape[0]
    # The label is the reference's clean action; "action" is what was executed (noise included).
    val_mse = fit_actor(
        model.actor,
        data["obs"],
        data["reference_action"],
        epochs=epochs,
        lr=1e-3,
        seed=seed,
        weights=sample_weights(task, data["obs"], release_weight),
    )
    rounds = []
    if dagger_rounds > 0:
        rounds = dagger(
            model,
            task,
            data["obs"],
            data["reference_action"],
            rounds=dagger_rounds,
            episodes=dagger_episodes,
            epochs=dagger_epochs,
            seed=seed,
            release_weight=release_weight,
        )
    model.actor_target.load_state_dict(model.actor.state_dict())

    # The reference transitions go into the replay buffer, num_envs at a time (its row shape).
    k = model.n_envs
    buffer = model.replay_buffer
    added = rows = 0
    for start in range(0, (n - k + 1) if prefill else 0, k):
        sl = slice(start, start + k)
        done = np.logical_or(data["terminated"][sl] > 0.5, data["truncated"][sl] > 0.5)
        infos = [
            {"TimeLimit.truncated": bool(tr > 0.5 and te < 0.5)}
            for te, tr in zip(data["terminated"][sl], data["truncated"][sl], strict=True)
        ]
        buffer.add(data["obs"][sl], data["next_obs"][sl], data["action"][sl], data["reward"][sl], done, infos)
        added += k
        rows += 1
        if rows >= buffer.buffer_size // 2:  # SB3 counts rows of n_envs transitions
            break  # leave room for the policy's own experience
    return {
        "dataset": str(dataset_path),
        "reference": data["header"].get("policy", "reference"),
        "datasetCommand": (
            f"npx tsx src/server/referenceDataset.ts --env {data['header']['env']} "
            f"--episodes {data['header']['episodes']} "
            f"--seed {data['header']['seed']} --noise {data['header']['noise']} --out {dataset_path}"
        ),
        "referenceDatasetQuality": {
            k: data["header"][k] for k in ("successRate", "meanRelativeVelocityError") if k in data["header"]
        },
        "transitions": int(n),
        "episodes": int(data["header"].get("episodes", 0)),
        "epochs": epochs,
        **({"releaseStepWeight": release_weight} if task == "throw" and release_weight != 1.0 else {}),
        "heldOutActionMse": round(val_mse, 6),
        "dagger": rounds,
        "replayPrefill": added,
        "seconds": round(time.monotonic() - started, 1),
    }
