"""`python -m cascade_train.bench [--sizes 256x256 128x128 64x64] [--updates 200] [--threads 1]`

The cost of one gradient update, the budget of every recipe (an RL run spends over 95 % of its
time in them): SB3's TD3 and DDPG as the trainer builds them (cascade_train.rl.make_model, on
the catch env), beside a plain torch TD3 update of the same networks and batch. When the two are
close, SB3's own overhead is not what a faster recipe has to cut (docs/design.md, "Decisions").
Prints one JSON object: per size, milliseconds per update (median of --repeats timings).
"""

from __future__ import annotations

import copy
import json
import statistics
import sys
import time
from dataclasses import dataclass, replace

import torch as th
import tyro


@dataclass(frozen=True)
class BenchSettings:
    sizes: tuple[str, ...] = ("256x256", "128x128", "64x64")
    """hidden layers of actor and critics, e.g. 256x256"""
    updates: int = 200
    """updates per timing"""
    repeats: int = 3
    """timings per measure (the median is reported)"""
    batch_size: int = 256
    threads: int = 1
    """torch threads (the recipes use 1)"""


def mlp(n_in: int, hidden: tuple[int, ...], n_out: int) -> th.nn.Sequential:
    layers: list[th.nn.Module] = []
    for width in hidden:
        layers += [th.nn.Linear(n_in, width), th.nn.ReLU()]
        n_in = width
    return th.nn.Sequential(*layers, th.nn.Linear(n_in, n_out))


class PlainTD3:
    """The TD3 update written directly in torch (twin critics, delayed actor, target smoothing,
    Polyak targets) on random replay data: what an own loop would cost per update."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...], batch: int):
        self.actor, self.q1, self.q2 = (
            mlp(obs_dim, hidden, act_dim),
            *(mlp(obs_dim + act_dim, hidden, 1) for _ in range(2)),
        )
        self.targets = [copy.deepcopy(n) for n in (self.actor, self.q1, self.q2)]
        self.opt_actor = th.optim.Adam(self.actor.parameters(), 3e-4)
        self.opt_critic = th.optim.Adam([*self.q1.parameters(), *self.q2.parameters()], 3e-4)
        n, self.batch = 100_000, batch
        self.data = [th.randn(n, obs_dim), th.rand(n, act_dim) * 2 - 1, th.randn(n, 1), th.randn(n, obs_dim)]
        self.calls = 0

    def update(self) -> None:
        idx = th.randint(0, self.data[0].shape[0], (self.batch,))
        o, a, r, o2 = (d[idx] for d in self.data)
        actor_t, q1_t, q2_t = self.targets
        with th.no_grad():
            noise = (th.randn_like(a) * 0.2).clamp(-0.5, 0.5)
            a2 = (th.tanh(actor_t(o2)) + noise).clamp(-1, 1)
            x2 = th.cat([o2, a2], 1)
            y = r + 0.99 * th.min(q1_t(x2), q2_t(x2))
        x = th.cat([o, a], 1)
        loss = ((self.q1(x) - y) ** 2).mean() + ((self.q2(x) - y) ** 2).mean()
        self.opt_critic.zero_grad()
        loss.backward()
        self.opt_critic.step()
        self.calls += 1
        if self.calls % 2:
            return
        actor_loss = -self.q1(th.cat([o, th.tanh(self.actor(o))], 1)).mean()
        self.opt_actor.zero_grad()
        actor_loss.backward()
        self.opt_actor.step()
        with th.no_grad():
            for net, target in zip((self.actor, self.q1, self.q2), self.targets, strict=True):
                for p, tp in zip(net.parameters(), target.parameters(), strict=True):
                    tp.mul_(0.995).add_(p, alpha=0.005)


def ms_per_update(run, updates: int, repeats: int) -> float:
    run(10)  # warm up
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        run(updates)
        times.append((time.perf_counter() - started) / updates * 1000)
    return round(statistics.median(times), 3)


def bench(s: BenchSettings) -> dict:
    from . import rl
    from .vec_env import EnvServerVecEnv

    th.set_num_threads(s.threads)
    out: dict = {"threads": s.threads, "batchSize": s.batch_size, "msPerUpdate": {}}
    env = EnvServerVecEnv("catch", 16, seed=0, refuse_reference=True)
    try:
        obs_dim, act_dim = env.observation_space.shape[0], env.action_space.shape[0]
        for size in s.sizes:
            hidden = tuple(int(w) for w in size.split("x"))
            row = {}
            for algo in ("td3", "ddpg"):
                settings = replace(
                    rl.RECIPES["catch"], algo=algo, net_arch=hidden, batch_size=s.batch_size, learning_starts=0
                )
                model = rl.make_model(settings, env)
                model.learn(total_timesteps=16 * 8)  # a few transitions to sample from
                row[f"sb3{algo.upper()}"] = ms_per_update(
                    lambda n, m=model: m.train(gradient_steps=n, batch_size=s.batch_size), s.updates, s.repeats
                )
            plain = PlainTD3(obs_dim, act_dim, hidden, s.batch_size)
            row["plainTorchTD3"] = ms_per_update(
                lambda n, p=plain: [p.update() for _ in range(n)], s.updates, s.repeats
            )
            out["msPerUpdate"][size] = row
            print(f"{size}: {row}", file=sys.stderr)
    finally:
        env.close()
    return out


def main(argv: list[str] | None = None) -> int:
    s = tyro.cli(BenchSettings, args=argv, prog="python -m cascade_train.bench")
    print(json.dumps(bench(s)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
