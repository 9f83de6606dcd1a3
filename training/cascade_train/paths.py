"""Where things live: the repository root (found from this file) and the paths under it."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
POLICIES_DIR = REPO_ROOT / "policies"
ENV_SPEC_PATH = POLICIES_DIR / "env-spec.json"
DOCS_DIR = REPO_ROOT / "docs"
RUNS_DIR = REPO_ROOT / "training" / "runs"
ENV_SERVER_ENTRY = REPO_ROOT / "src" / "server" / "envServer.ts"
# What the client starts: bundles ENV_SERVER_ENTRY with esbuild and runs it (a cheaper env step).
ENV_SERVER_LAUNCHER = REPO_ROOT / "scripts" / "env-server.mjs"


def rel(path: Path) -> str:
    """`path` relative to the repository root when it is inside it (commands stay portable)."""
    try:
        return str(path.resolve().relative_to(REPO_ROOT))
    except ValueError:
        return str(path)
