"""Seeds and nuisance draws, derived only from the protocol and the session's identity.

Entropy of a session (``session_entropy``), a list of non-negative integers::

    [study seed (protocol),
     int(protocol_sha256, 16)                      # 256-bit profile hash,
     int.from_bytes(sha256(study.encode()), "big"),     # 256-bit,
     int.from_bytes(sha256(condition.encode()), "big"), # 256-bit,
     session index (1-based)]

Streams are ``SeedSequence(entropy, spawn_key=key)`` with

- ``(0, v)``        session-level nuisance variable v,
- ``(1, p, v)``     pair-level nuisance variable v of paired repetition p (1-based),
- ``(2, p)``        controller order within pair p,

where ``v = sha256(variable name) mod 2**32``. The session seed handed to ``sim``
is ``SeedSequence(entropy).generate_state(1, uint64)[0] >> 1`` (63 bits). Each
variable has its own stream, so adding a variable to a noise model does not change
the others; variables and arms are handled in sorted order, so YAML order does not
matter; nothing depends on time, job order or the machine.
"""

from typing import Any

import numpy as np

from pipeline.protocol.canonical import digest_int

SESSION_STREAM, PAIR_STREAM, ORDER_STREAM = 0, 1, 2


def session_entropy(study_seed: int, protocol_sha256: str, study: str, condition: str,
                    session: int) -> list[int]:
    """The SeedSequence entropy of one session (module docstring)."""
    return [int(study_seed), int(protocol_sha256, 16), digest_int(study),
            digest_int(condition), int(session)]


def _variable_key(name: str) -> int:
    return digest_int(name) % 2**32


def _generator(entropy: list[int], *key: int) -> np.random.Generator:
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(entropy, spawn_key=key)))


def session_seed(entropy: list[int]) -> int:
    """63-bit seed of the session, recorded in the spec and every output."""
    return int(np.random.SeedSequence(entropy).generate_state(1, dtype=np.uint64)[0] >> 1)


def draw(dist: dict[str, Any], rng: np.random.Generator) -> float:
    """One value of a protocol distribution (constant | normal | uniform)."""
    if dist["dist"] == "constant":
        return float(dist["value"])
    if dist["dist"] == "normal":
        return float(rng.normal(dist["mean"], dist["sd"]))
    if dist["dist"] == "uniform":
        return float(rng.uniform(dist["low"], dist["high"]))
    raise ValueError(f"unknown distribution {dist['dist']!r}")


def session_nuisance(model: dict, entropy: list[int]) -> dict[str, float]:
    """Session-level nuisance, drawn once per session."""
    return {name: draw(dist, _generator(entropy, SESSION_STREAM, _variable_key(name)))
            for name, dist in sorted(model["session"].items())}


def pair_nuisance(model: dict, entropy: list[int], pair: int) -> dict[str, float]:
    """Pair-level nuisance of paired repetition ``pair``, shared by all its arms."""
    return {name: draw(dist, _generator(entropy, PAIR_STREAM, pair, _variable_key(name)))
            for name, dist in sorted(model["pair"].items())}


def arm_order(arms: list[str], entropy: list[int], pair: int) -> list[str]:
    """The arms of pair ``pair`` in their seeded random run order."""
    ordered = sorted(arms)
    permutation = _generator(entropy, ORDER_STREAM, pair).permutation(len(ordered))
    return [ordered[i] for i in permutation]
