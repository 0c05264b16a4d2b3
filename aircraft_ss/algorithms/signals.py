"""Sub-systems and interconnections that keep every signal and state name.

python-control's own tools lose names along the way: indexing
``sys[outputs, inputs]`` renames the states ``x[0], x[1], ...``;
``control.feedback`` and ``control.series`` return ``u[0]``, ``y[0]``;
``control.interconnect`` keeps them only if every name is passed again, and
warns about each output nobody reads ("Unused output(s)", some 35 of them
around the aircraft plant). This module is the one place where the package
selects and connects systems:

- :func:`subsystem` -- outputs and inputs by name, states and names kept;
- :func:`connect_by_name` -- :func:`control.interconnect` by signal names (as
  MATLAB's ``connect``), with the external inputs and outputs chosen by
  name and no warning for outputs that are simply not needed;
- :func:`series_by_name` and :func:`close_loop_by_name` -- the two everyday connections built
  on :func:`connect_by_name`.

The names say how these differ from python-control's ``connect``, ``series``
and ``feedback``: signals are joined by name, and :func:`close_loop_by_name`
applies **no sign** -- the controller's outputs drive the plant inputs of the
same names as they are (python-control's ``feedback`` subtracts). The
controllers of :mod:`aircraft_ss.active` carry their own sign for exactly
this connection. The names of version 0.1 (``connect``, ``series``,
``feedback``) still work for one release, with a ``DeprecationWarning``.

Recipe (what :func:`close_loop_by_name` does): name the controller's inputs as the
plant outputs it reads and its outputs as the plant inputs it drives, then

>>> import control
>>> from aircraft_ss import paper_model
>>> from aircraft_ss.algorithms.signals import close_loop_by_name, subsystem
>>> plant = subsystem(paper_model().to_statespace(), inputs=["r_n", "u_n"], name="plant")
>>> damper = control.ss([], [], [], [[-2e4]], inputs="y_f_dot", outputs="u_n",
...                     name="damper")
>>> loop = close_loop_by_name(plant, damper, inputs=["r_n"], outputs=["y_f", "u_n"])
>>> loop.input_labels, loop.output_labels, loop.state_labels[:2]
(['r_n'], ['y_f', 'u_n'], ['y_tn', 'y_tl'])

The same with python-control alone::

    control.interconnect([plant, damper], inputs=["r_n"], outputs=["y_f", "u_n"],
                         states=plant.state_labels + damper.state_labels,
                         ignore_outputs=[...every output nobody reads...])
"""

from __future__ import annotations

from collections.abc import Sequence

import control
import numpy as np

from .._checks import suggest
from .._deprecation import renamed

__all__ = ["subsystem", "connect_by_name", "series_by_name", "close_loop_by_name"]


def _as_list(names, argument: str) -> list[str]:
    if isinstance(names, str):
        return [names]
    try:
        out = list(names)
    except TypeError:
        raise ValueError(f"{argument}: expected a signal name or a list of names, "
                         f"got {names!r}") from None
    bad = [n for n in out if not isinstance(n, str)]
    if bad:
        raise ValueError(f"{argument}: signal names must be strings, got {bad[0]!r}")
    return out


def _indices(names, available, argument: str, sysname: str) -> list[int]:
    unknown = [n for n in names if n not in available]
    if unknown:
        raise ValueError(f"{argument}: {sysname!r} has no signal(s) "
                         f"{', '.join(map(repr, unknown))}{suggest(unknown[0], available)}; "
                         f"available: {', '.join(available)}")
    return [available.index(n) for n in names]


def _check_ss(sys, argument: str = "sys") -> control.StateSpace:
    if not isinstance(sys, control.StateSpace):
        raise ValueError(f"{argument}: expected a control.StateSpace, got {type(sys).__name__}")
    return sys


def subsystem(sys: control.StateSpace, outputs=None, inputs=None,
              name: str | None = None) -> control.StateSpace:
    """The channels ``outputs`` x ``inputs`` of a plant, every name kept.

    Parameters
    ----------
    sys : control.StateSpace
        The system (any units).
    outputs : str or sequence of str, optional
        Output names, in the order wanted (default: all).
    inputs : str or sequence of str, optional
        Input names, in the order wanted (default: all).
    name : str, optional
        Name of the result (default ``sys.name``).

    Returns
    -------
    control.StateSpace
        The same ``A`` and states (names and units of `sys`), the columns
        of ``B``, ``D`` for `inputs` and the rows of ``C``, ``D`` for
        `outputs`, with their names; same ``dt``.

    Raises
    ------
    ValueError
        If `sys` is not a StateSpace or a name is not one of its signals
        (the message names it).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> sys = paper_model().to_statespace()
    >>> g = subsystem(sys, "y_h_ddot", "r_n")
    >>> g.input_labels, g.output_labels, g.state_labels[:3], g.name
    (['r_n'], ['y_h_ddot'], ['y_tn', 'y_tl', 'y_tr'], 'paper_full')
    """
    _check_ss(sys)
    outputs = list(sys.output_labels) if outputs is None else _as_list(outputs, "outputs")
    inputs = list(sys.input_labels) if inputs is None else _as_list(inputs, "inputs")
    rows = _indices(outputs, list(sys.output_labels), "outputs", sys.name)
    cols = _indices(inputs, list(sys.input_labels), "inputs", sys.name)
    A, B, C, D = (np.asarray(M) for M in (sys.A, sys.B, sys.C, sys.D))
    return control.ss(A, B[:, cols], C[rows], D[np.ix_(rows, cols)], sys.dt,
                      states=list(sys.state_labels), inputs=inputs, outputs=outputs,
                      name=sys.name if name is None else name)


def connect_by_name(systems: Sequence[control.StateSpace], inputs, outputs,
            name: str | None = None, states=None) -> control.StateSpace:
    """Connect systems by signal names (MATLAB's ``connect``), every name kept.

    Each input of a system is driven by the output of the same name of
    another system (python-control's automatic connection); the external
    inputs and outputs are chosen by name.

    Parameters
    ----------
    systems : sequence of control.StateSpace
        The blocks, each with a distinct ``name``; an output name may occur
        in one block only.
    inputs : str or sequence of str
        External inputs: names of block inputs that no block output drives.
    outputs : str or sequence of str
        External outputs: names of block outputs.
    name : str, optional
        Name of the result (default: the block names joined by ``"_"``).
    states : sequence of str, optional
        State names (default: the blocks' state names in order, if they are
        unique, else ``"<block>_<state>"``).

    Returns
    -------
    control.StateSpace
        The interconnection, with inputs `inputs`, outputs `outputs` and
        named states (units those of the blocks).

    Raises
    ------
    ValueError
        For a block that is not a StateSpace, duplicate block names, an
        external input or output that no block has, or an output name that
        two blocks produce.

    Notes
    -----
    Outputs that nothing reads and that are not external are passed to
    :func:`control.interconnect` as ``ignore_outputs``: a plant with many
    outputs is normal, so no "Unused output(s)" warning is issued. A block
    input that nothing drives and that is not an external input still
    gives python-control's "Unused input(s)" warning: that is a real
    mistake.

    Examples
    --------
    >>> import control
    >>> g = control.ss([[-1.0]], [[1.0, 1.0]], [[1.0]], [[0.0, 0.0]], inputs=["u", "d"],
    ...                outputs="y", states="x", name="g")
    >>> k = control.ss([], [], [], [[-3.0]], inputs=["y"], outputs=["u"], name="k")
    >>> sys = connect_by_name([g, k], inputs=["d"], outputs=["y", "u"])
    >>> sys.state_labels, sys.A.tolist(), sys.output_labels     # pole -1 - 3
    (['x'], [[-4.0]], ['y', 'u'])
    """
    blocks = [_check_ss(s, f"systems[{i}]") for i, s in enumerate(systems)]
    names = [s.name for s in blocks]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"systems: block names must be distinct, {dup[0]!r} repeats")
    inputs = _as_list(inputs, "inputs")
    outputs = _as_list(outputs, "outputs")
    produced = [o for s in blocks for o in s.output_labels]
    twice = sorted({o for o in produced if produced.count(o) > 1})
    if twice:
        raise ValueError(f"systems: output {twice[0]!r} is produced by more than one block")
    consumed = {i for s in blocks for i in s.input_labels}
    for i in inputs:
        if i not in consumed:
            raise ValueError(f"inputs: no block has an input {i!r}")
    for o in outputs:
        if o not in produced:
            raise ValueError(f"outputs: no block has an output {o!r}")
    if states is None:
        all_states = [x for s in blocks for x in s.state_labels]
        if len(set(all_states)) != len(all_states):
            all_states = [f"{s.name}_{x}" for s in blocks for x in s.state_labels]
        states = all_states
    unread = [f"{s.name}.{o}" for s in blocks for o in s.output_labels
              if o not in consumed and o not in outputs]
    return control.interconnect(
        blocks, inputs=inputs, outputs=outputs, states=list(states),
        ignore_outputs=unread or None, name=name or "_".join(names))


def series_by_name(*systems: control.StateSpace, name: str | None = None) -> control.StateSpace:
    """Systems in series, each output feeding the next block's input of the same name.

    Parameters
    ----------
    *systems : control.StateSpace
        Two or more blocks, first to last, with distinct names.
    name : str, optional
        Name of the result (default: the block names joined by ``"_"``).

    Returns
    -------
    control.StateSpace
        Inputs those of the first block, outputs those of the last, states
        of all blocks in order (names kept).

    Raises
    ------
    ValueError
        For fewer than two blocks, or if no output of a block names an
        input of the next one.

    Examples
    --------
    >>> import control
    >>> a = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs="u", outputs="v",
    ...                states="xa", name="a")
    >>> b = control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]], inputs="v", outputs="y",
    ...                states="xb", name="b")
    >>> ab = series_by_name(a, b)
    >>> ab.input_labels, ab.output_labels, ab.state_labels
    (['u'], ['y'], ['xa', 'xb'])
    >>> float(ab.dcgain())
    0.5
    """
    if len(systems) < 2:
        raise ValueError("systems: series needs at least two blocks")
    for k, (s, t) in enumerate(zip(systems, systems[1:])):
        _check_ss(s, f"systems[{k}]")
        _check_ss(t, f"systems[{k + 1}]")
        if not set(s.output_labels) & set(t.input_labels):
            raise ValueError(f"systems[{k + 1}]: no input of {t.name!r} is named as an output "
                             f"of {s.name!r} ({', '.join(s.output_labels)})")
    return connect_by_name(systems, inputs=list(systems[0].input_labels),
                   outputs=list(systems[-1].output_labels), name=name)


def close_loop_by_name(plant: control.StateSpace, controller: control.StateSpace, inputs=None,
             outputs=None, name: str | None = None) -> control.StateSpace:
    """Close a loop by names: the controller reads plant outputs and drives plant inputs.

    Parameters
    ----------
    plant : control.StateSpace
        The plant.
    controller : control.StateSpace
        Inputs named as plant outputs, outputs named as plant inputs; it
        carries its own sign (``u = -K y`` is a controller with ``D = -K``):
        the connection adds nothing.
    inputs : str or sequence of str, optional
        External inputs (default: the plant inputs the controller does not
        drive).
    outputs : str or sequence of str, optional
        External outputs (default: every plant output, then the controller
        outputs).
    name : str, optional
        Name of the result (default ``"<controller>_closed_loop"``).

    Returns
    -------
    control.StateSpace
        The closed loop, states the plant's then the controller's (names
        kept).

    Raises
    ------
    ValueError
        If a controller input is not a plant output or a controller output
        not a plant input (the message names it), or as for :func:`connect_by_name`.

    Examples
    --------
    >>> import control
    >>> g = control.ss([[0.0, 1.0], [-4.0, 0.0]], [[0.0, 0.0], [1.0, 1.0]],
    ...                [[1.0, 0.0], [0.0, 1.0]], [[0.0, 0.0], [0.0, 0.0]], inputs=["f", "w"],
    ...                outputs=["x", "v"], states=["x", "x_dot"], name="g")
    >>> c = control.ss([], [], [], [[-0.4]], inputs="v", outputs="f", name="c")
    >>> loop = close_loop_by_name(g, c, outputs=["x"])
    >>> loop.input_labels, loop.A.tolist()        # x'' + 0.4 x' + 4 x = w
    (['w'], [[0.0, 1.0], [-4.0, -0.4]])
    """
    _check_ss(plant, "plant")
    _check_ss(controller, "controller")
    _indices(list(controller.input_labels), list(plant.output_labels), "controller inputs",
             plant.name)
    _indices(list(controller.output_labels), list(plant.input_labels), "controller outputs",
             plant.name)
    if inputs is None:
        inputs = [u for u in plant.input_labels if u not in controller.output_labels]
    if outputs is None:
        outputs = list(plant.output_labels) + list(controller.output_labels)
    return connect_by_name([plant, controller], inputs=inputs, outputs=outputs,
                   name=name or f"{controller.name}_closed_loop",
                   states=list(plant.state_labels) + list(controller.state_labels))


# names of version 0.1: they read as python-control's functions of the same
# name, whose sign convention (feedback subtracts) is not this module's
connect = renamed(connect_by_name, "aircraft_ss.algorithms.signals.connect",
                  "aircraft_ss.algorithms.signals.connect_by_name")
series = renamed(series_by_name, "aircraft_ss.algorithms.signals.series",
                 "aircraft_ss.algorithms.signals.series_by_name")
feedback = renamed(close_loop_by_name, "aircraft_ss.algorithms.signals.feedback",
                   "aircraft_ss.algorithms.signals.close_loop_by_name")
