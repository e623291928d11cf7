"""The agents compiled into tat-sumo, for :func:`tat_sumo.evaluate`: they run wholly in
Rust (no Python per tick), exactly as ``tat-sumo eval --agent ...`` runs them.

- :class:`Expert`: the privileged rule-based expert (``--agent expert``).
- :class:`TAT`: the shipped TAT-CT (``--agent tat``), or a TAT-CT model folder
  (``--agent tat-ct --model DIR``), e.g. weights trained in PyTorch and saved as
  safetensors under the candle model's parameter names.
- :class:`GRU`: the shipped GRU baseline (``--agent gru``) or a GRU model folder.
- :class:`Builtin`: any ``--agent`` kind (``tat-rt``, ``tet``, ``cilrs``, ...).

A model folder is loaded once when the object is made, so a bad one (missing files,
wrong parameter names or shapes, a rig that does not match) raises here.
"""

import os

from . import _native


class BuiltinAgent:
    """A built-in agent: its ``--agent`` kind, model folder and creep controller."""

    kind = None

    def __init__(self, kind=None, model=None, creep=True):
        kind = kind or self.kind
        if kind is None:
            raise ValueError("agent: no kind given")
        self.kind = kind
        self.model = None if model is None else os.fspath(model)
        self.creep = bool(creep)
        _native.check_agent(self.kind, self.model, self.creep)

    def argv(self):
        """The ``tat-sumo eval`` flags naming this agent."""
        a = ["--agent", self.kind]
        if self.model is not None:
            a += ["--model", self.model]
        if not self.creep:
            a.append("--no-creep")
        return a

    def __repr__(self):
        return f"{type(self).__name__}(kind={self.kind!r}, model={self.model!r}, creep={self.creep})"


class Builtin(BuiltinAgent):
    """Any built-in kind: ``Builtin("tat-rt", model="DIR")``."""


class Expert(BuiltinAgent):
    """The privileged rule-based expert."""

    kind = "expert"

    def __init__(self):
        super().__init__("expert")


class TAT(BuiltinAgent):
    """TAT: the shipped default (``models/tat``, TAT-CT fine-tuned with two DAgger rounds)
    or the TAT-CT model folder ``model`` (the paper's: ``models/tat-ct``)."""

    def __init__(self, model=None, creep=True):
        super().__init__("tat" if model is None else "tat-ct", model, creep)


class GRU(BuiltinAgent):
    """The GRU-decoder baseline: the shipped model (``models/gru``) or ``model``."""

    def __init__(self, model=None, creep=True):
        super().__init__("gru", model, creep)
