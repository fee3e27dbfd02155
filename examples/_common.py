"""What the examples share: a JSON writer for records holding numpy values."""
import json
import math

import numpy as np


def jsonable(x):
    """numpy arrays and scalars as lists and numbers; inf and NaN as null (JSON has neither)."""
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple, np.ndarray)):
        return [jsonable(v) for v in (x.tolist() if isinstance(x, np.ndarray) else x)]
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def write_json(path, record):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(jsonable(record), f, indent=2)
        f.write("\n")
