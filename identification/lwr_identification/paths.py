"""Where the project's files are, for the command-line tools' defaults and their provenance."""

import hashlib
import os
import subprocess
import sys


def project_root():
    """The repository root (this package is identification/lwr_identification/)."""
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def reference_urdf():
    """The reference robot description (box-approximated inertias)."""
    return os.path.join(project_root(), "resources", "kuka_lwr4plus.urdf")


def identified_dir():
    return os.path.join(project_root(), "resources", "identified")


def identified_urdf():
    """The identified robot description the arm FMU loads by default."""
    return os.path.join(identified_dir(), "lwr4plus_identified.urdf")


def identification_json():
    """What scripts/identify wrote for the identified description: parameters, errors, provenance."""
    return os.path.join(identified_dir(), "lwr4plus_identification.json")


def default_fmu():
    return os.path.join(project_root(), "build", "fmus", "LwrArm")


def shared_recordings():
    """measurements_1.csv and _2.csv of ../shared/data/lwr4plus-real next to the clone (None when absent)."""
    base = os.path.join(os.path.dirname(project_root()), "shared", "data", "lwr4plus-real")
    paths = [os.path.join(base, f"measurements_{i}.csv") for i in (1, 2)]
    return paths if all(os.path.isfile(p) for p in paths) else None


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            h.update(block)
    return h.hexdigest()


def git_commit():
    """The commit of the checkout (None outside git), for provenance."""
    try:
        out = subprocess.run(["git", "-C", project_root(), "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=10)
        return out.stdout.strip() if out.returncode == 0 else None
    except OSError:
        return None


def shown_path(path):
    """A path relative to the project when inside it, else the file name (no user's home in provenance)."""
    path = os.path.abspath(path)
    root = project_root()
    return os.path.relpath(path, root) if path.startswith(root + os.sep) else os.path.basename(path)


def describe_file(path):
    """Name and checksum of an input file (for provenance)."""
    return {"file": shown_path(path), "sha256": sha256(path)}


def fail(message, status=1):
    """Prints an error for the command line and exits with a non-zero status."""
    print(f"{os.path.basename(sys.argv[0])}: error: {message}", file=sys.stderr)
    sys.exit(status)
