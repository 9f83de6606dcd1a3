"""Python client of the Node env server (protocol: docs/env-server.md, src/server/protocol.ts).

Starts `node scripts/env-server.mjs` (the bundled src/server/envServer.ts) as a child process,
exchanges binary frames over
its stdin/stdout, and raises EnvServerDied with the exit status and stderr tail the moment the
process is gone.
"""

from __future__ import annotations

import collections
import json
import os
import shutil
import struct
import subprocess
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np

from .paths import ENV_SERVER_LAUNCHER, REPO_ROOT

PROTOCOL_VERSION = 1
OP_SPEC, OP_RESET, OP_STEP, OP_CLOSE, OP_REFERENCE, OP_ERROR = 1, 2, 3, 4, 5, 0xEE
FLAG_TERMINATED, FLAG_TRUNCATED = 1, 2
_HEADER = struct.Struct("<II")


class EnvServerError(RuntimeError):
    """The server answered a request with an error frame."""


class EnvServerDied(RuntimeError):
    """The server process exited (or closed its stdout) while a reply was awaited."""


def one_line(err: BaseException) -> str:
    """The line of an env-server error a person needs: the server's own `env-server: ...` reason
    when its stderr tail has one, else the first line."""
    lines = [line.strip() for line in str(err).splitlines() if line.strip()]
    said = [line for line in lines if line.startswith("env-server:")]
    return said[0] if said else (lines[0] if lines else type(err).__name__)


@dataclass
class StepResult:
    obs: np.ndarray  # (n, obsSize) float32; a new episode's first obs where one ended
    rewards: np.ndarray  # (n,) float32
    terminated: np.ndarray  # (n,) bool
    truncated: np.ndarray  # (n,) bool
    final_obs: np.ndarray  # (n, obsSize) float32; zeros where no episode ended
    final_info: dict[int, dict[str, Any]]


def node_executable() -> str:
    node = os.environ.get("CASCADE_NODE") or shutil.which("node")
    if not node:
        raise EnvServerDied("cannot start the env server: `node` not found on PATH (set CASCADE_NODE)")
    return node


class EnvServer:
    """One env server process hosting `num_envs` copies of env `env`."""

    def __init__(
        self,
        env: str,
        num_envs: int,
        seed: int = 0,
        config: dict | None = None,
        refuse_reference: bool = False,
    ):
        self.env_name = env
        self.num_envs = num_envs
        # Reference-action answers received (op 5); a run started with refuse_reference gets none.
        self.reference_queries = 0
        args = [
            node_executable(),
            str(ENV_SERVER_LAUNCHER),
            "--env",
            env,
            "--envs",
            str(num_envs),
            "--seed",
            str(seed),
            "--config",
            json.dumps(config or {}),
            *(["--no-reference"] if refuse_reference else []),
        ]
        self._proc = subprocess.Popen(
            args,
            cwd=REPO_ROOT,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            bufsize=0,
        )
        self._stderr_tail: collections.deque[str] = collections.deque(maxlen=40)
        threading.Thread(target=self._drain_stderr, daemon=True).start()
        self._closed = False
        self.spec = self._request_json(OP_SPEC, b"")
        if self.spec.get("protocolVersion") != PROTOCOL_VERSION:
            raise EnvServerError(
                f"env server speaks protocol {self.spec.get('protocolVersion')}, this client {PROTOCOL_VERSION}"
            )
        if refuse_reference and self.spec.get("referenceRefused") is not True:
            raise EnvServerError("env server did not confirm --no-reference (referenceRefused missing from its spec)")
        self.obs_size = int(self.spec["obsSize"])
        self.action_size = int(self.spec["actionSize"])
        self._flags_bytes = (num_envs + 3) // 4 * 4

    # -- plumbing ---------------------------------------------------------------------------------

    def _drain_stderr(self) -> None:
        assert self._proc.stderr is not None
        for line in iter(self._proc.stderr.readline, b""):
            self._stderr_tail.append(line.decode("utf8", "replace").rstrip())

    def _died(self, what: str) -> EnvServerDied:
        try:
            code = self._proc.wait(timeout=2)
        except subprocess.TimeoutExpired:
            code = None
        status = "still running" if code is None else (f"signal {-code}" if code < 0 else f"code {code}")
        # Give the stderr thread a moment to collect the last words.
        threading.Event().wait(0.05)
        tail = "\n".join(self._stderr_tail)
        return EnvServerDied(f"env server {what} ({status})" + (f":\n{tail}" if tail else ""))

    def _read_exact(self, n: int) -> bytes:
        assert self._proc.stdout is not None
        chunks, got = [], 0
        while got < n:
            chunk = self._proc.stdout.read(n - got)
            if not chunk:
                raise self._died("exited while a reply was awaited")
            chunks.append(chunk)
            got += len(chunk)
        return b"".join(chunks)

    def request(self, op: int, body: bytes) -> bytes:
        """Sends one frame and returns the reply body; error frames raise EnvServerError."""
        if self._closed:
            raise EnvServerError("env server already closed")
        assert self._proc.stdin is not None
        try:
            self._proc.stdin.write(_HEADER.pack(len(body), op) + body)
        except (BrokenPipeError, OSError):
            raise self._died("is gone (its stdin is closed)") from None
        length, reply_op = _HEADER.unpack(self._read_exact(_HEADER.size))
        reply = self._read_exact(length)
        if reply_op == OP_ERROR:
            raise EnvServerError(reply.decode("utf8", "replace"))
        if reply_op != op:
            raise EnvServerError(f"expected reply opcode {op}, got {reply_op}")
        return reply

    def _request_json(self, op: int, body: bytes) -> Any:
        return json.loads(self.request(op, body).decode("utf8"))

    # -- protocol ---------------------------------------------------------------------------------

    def reset(self, seeds: list[int | None] | None = None) -> tuple[np.ndarray, list[dict]]:
        seeds = seeds if seeds is not None else [None] * self.num_envs
        if len(seeds) != self.num_envs:
            raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} envs")
        values = [float("nan") if s is None else float(s) for s in seeds]
        body = struct.pack(f"<I{self.num_envs}d", self.num_envs, *values)
        reply = self.request(OP_RESET, body)
        k = self.num_envs * self.obs_size
        obs = np.frombuffer(reply, dtype="<f4", count=k).reshape(self.num_envs, self.obs_size).copy()
        (json_len,) = struct.unpack_from("<I", reply, 4 * k)
        infos = json.loads(reply[4 * k + 4 : 4 * k + 4 + json_len].decode("utf8"))
        return obs, infos

    def step(self, actions: np.ndarray) -> StepResult:
        a = np.ascontiguousarray(actions, dtype="<f4")
        if a.shape != (self.num_envs, self.action_size):
            raise ValueError(f"step: actions of shape {a.shape}, expected {(self.num_envs, self.action_size)}")
        reply = self.request(OP_STEP, struct.pack("<I", self.num_envs) + a.tobytes())
        n, d = self.num_envs, self.obs_size
        o = 0
        obs = np.frombuffer(reply, dtype="<f4", count=n * d, offset=o).reshape(n, d).copy()
        o += 4 * n * d
        rewards = np.frombuffer(reply, dtype="<f4", count=n, offset=o).copy()
        o += 4 * n
        flags = np.frombuffer(reply, dtype=np.uint8, count=n, offset=o)
        o += self._flags_bytes
        final_obs = np.frombuffer(reply, dtype="<f4", count=n * d, offset=o).reshape(n, d).copy()
        o += 4 * n * d
        (json_len,) = struct.unpack_from("<I", reply, o)
        raw = json.loads(reply[o + 4 : o + 4 + json_len].decode("utf8")) if json_len > 2 else {}
        return StepResult(
            obs=obs,
            rewards=rewards,
            terminated=(flags & FLAG_TERMINATED) != 0,
            truncated=(flags & FLAG_TRUNCATED) != 0,
            final_obs=final_obs,
            final_info={int(k): v for k, v in raw.items()},
        )

    def run_episodes(self, seeds: list[int], act, max_steps: int = 2000) -> tuple[np.ndarray, list[dict]]:
        """One episode in each env, reset with `seeds`, acting with `act(obs) -> actions`: each
        episode's return and final info (empty for one still running after `max_steps`)."""
        obs, _ = self.reset(seeds)
        returns = np.zeros(self.num_envs)
        done = np.zeros(self.num_envs, dtype=bool)
        ends: list[dict] = [{} for _ in range(self.num_envs)]
        for _ in range(max_steps):
            r = self.step(act(obs))
            returns += np.where(done, 0.0, r.rewards)
            for i in np.flatnonzero((r.terminated | r.truncated) & ~done):
                ends[i] = r.final_info.get(int(i), {})
                done[i] = True
            if done.all():
                break
            obs = r.obs
        return returns, ends

    def reference(self, obs: np.ndarray) -> np.ndarray:
        """The scripted reference controller's actions for a batch of observations."""
        o = np.ascontiguousarray(obs, dtype="<f4").reshape(-1, self.obs_size)
        reply = self.request(OP_REFERENCE, struct.pack("<I", o.shape[0]) + o.tobytes())
        self.reference_queries += 1
        return np.frombuffer(reply, dtype="<f4").reshape(o.shape[0], self.action_size).copy()

    def close(self) -> None:
        if self._closed:
            return
        try:
            self.request(OP_CLOSE, b"")
        except (EnvServerDied, EnvServerError):
            pass
        self._closed = True
        try:
            if self._proc.stdin:
                self._proc.stdin.close()
            self._proc.wait(timeout=10)
        except (OSError, subprocess.TimeoutExpired):
            self._proc.kill()
            self._proc.wait()

    def kill(self) -> None:
        """Kills the process (tests use it to check that death is reported)."""
        self._proc.kill()
        self._proc.wait()

    def __enter__(self) -> EnvServer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            if not self._closed and self._proc.poll() is None:
                self._proc.kill()
        except Exception:
            pass
