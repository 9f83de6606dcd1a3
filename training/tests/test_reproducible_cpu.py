"""A seeded run must give the same file on another x86 machine: the package pins the instruction
set of torch's CPU kernels before torch loads (cascade_train/__init__.py)."""

import os
import re
import subprocess
import sys

PROBE = (
    "import os, cascade_train, torch; a = torch.ones(64, 64); (a @ a).sum(); "
    "print('pinned', os.environ['MKL_CBWR'], torch.backends.cpu.get_cpu_capability())"
)


def run_probe(env: dict[str, str]) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)


def clean_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("MKL_CBWR", "ATEN_CPU_CAPABILITY", "ONEDNN_MAX_CPU_ISA")}
    return {**env, "MKL_VERBOSE": "1"}


def test_importing_the_package_pins_mkl_and_aten_to_avx2():
    out = run_probe(clean_env())
    assert "pinned AVX2,STRICT AVX2" in out.stdout
    # MKL says which reproducibility mode each call ran under: AVX2 on Intel processors, its
    # automatic branch on others (AMD), strict on both.
    assert re.search(r"CNR:(AVX2|AUTO),STRICT", out.stdout + out.stderr)


def test_a_value_already_set_is_kept():
    out = run_probe({**clean_env(), "MKL_CBWR": "COMPATIBLE"})
    assert "CNR:COMPATIBLE" in out.stdout + out.stderr
