"""Study rows (the JSON of ``gallop study``) as columns ready for ``pandas.DataFrame``."""

import math

import numpy as np


def columns(rows):
    """The rows of a study as a dict of columns: numbers as float arrays with ``nan`` where
    the command line's JSON has ``null``, ``error`` as a list of strings (``""`` where the
    point was analysed)."""
    keys = []
    for row in rows:
        for key in row:
            if key not in keys:
                keys.append(key)
    out = {}
    for key in keys:
        if key == "error":
            out[key] = [row.get(key, "") for row in rows]
        else:
            out[key] = np.array(
                [math.nan if row.get(key) is None else row[key] for row in rows],
                dtype=float,
            )
    return out
