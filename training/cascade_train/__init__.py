"""Cascade training: SB3 DDPG/TD3 against the Node env server, ONNX export, parity checks.

Importing the package pins the instruction set of torch's CPU kernels before torch loads, so a
seeded run gives the same file on any x86 machine with AVX2 (docs/training.md, "Reproducible
from any machine"): MKL's conditional numerical reproducibility at AVX2, strict; ATen's own
vectorised kernels and oneDNN at AVX2. Without it, MKL and ATen pick the host's widest
instructions (AVX-512 on some Xeons, AVX2 on others), whose float sums round differently, and a
run diverges from the same run on another machine. A value already in the environment is kept.
"""

import os

CPU_REPRODUCIBILITY = {
    "MKL_CBWR": "AVX2,STRICT",
    "ATEN_CPU_CAPABILITY": "avx2",
    "ONEDNN_MAX_CPU_ISA": "AVX2",
}
for _name, _value in CPU_REPRODUCIBILITY.items():
    os.environ.setdefault(_name, _value)
