"""Integration of the piecewise-smooth models: RK4 stages, event location, steppers.

Modules
-------
* :mod:`~roll.integrate.rk4`: the forcing-aligned grid (sine table) and one RK4 step.
* :mod:`~roll.integrate.events`: THE event machinery (Brent root finder, cubic Hermite
  grazing test, surface values at step ends, ``LOCATE_FTOL``, ``MAX_BRENT_ITER``).
* :mod:`~roll.integrate.forcing`: the forcing source (harmonic sine table, or a
  per-trajectory table, its exact in-step sum and ice arrivals), chosen at compile time.
* :mod:`~roll.integrate.kernel`: the scalar stepper (one trajectory).
* :mod:`~roll.integrate.lanes`: the lockstep lane kernel (many trajectories, SIMD),
  bit-identical to the scalar stepper.
* :mod:`~roll.integrate.batch`: many initial conditions over threads.
* :mod:`~roll.integrate.forced`: many initial conditions, each under its own F(tau).
* :mod:`~roll.integrate.trajectory`: one trajectory to a dataset.

The stepper contract
--------------------
Like scipy's ``OdeSolver`` (``scipy/integrate/_ivp/base.py``), every stepper here
(the scalar kernel, the lane kernel's slow path, the chapter-5 kernel of
:mod:`roll.experiment.kernel`) follows one written contract, so that events are
treated the same way everywhere:

1. **Grid.**  Fixed steps of length h on a grid aligned with the forcing period
   (h = T / N); the step from grid point n to n + 1 is always completed (by
   substeps after events), so every N-th grid point is a Poincare sample and
   results never depend on where events fall.
2. **Frozen mode.**  Within a (sub)step the mode is frozen and the mode's smooth
   field is integrated by classical RK4, the first stage given (the end slope of
   the previous substep).
3. **Candidates.**  After each (sub)step, for every switching surface g = c0 x0 +
   c1 x1 + c2 (``g >= 0`` inside the mode; capsize included) with values g0, g1
   and scaled slopes d0, d1 at both ends (:func:`events.surface_values`):
   ``g0 <= 0`` with ``d0 < 0`` (on the surface, moving out) crosses at once;
   ``g1 < 0`` is a sign change; ``g0 > 0, d0 < 0 < d1`` is a grazing candidate,
   kept if the cubic Hermite minimum (:func:`events.hermite_extremum`) is negative
   and the substep evaluated there confirms it.  A stepper that has just left a
   surface needs a point inside first (the Hermite maximum, confirmed).
4. **Location.**  Each candidate's offset is the root of phi(theta) = g(RK4
   substep of length theta) on its bracket, found by :func:`events.brent` to
   ``|phi| <= LOCATE_FTOL`` (1e-13), within at most ``MAX_BRENT_ITER``
   evaluations; the earliest crossing wins.  The stepper passes its own phi as a
   jitted ``f(theta, args)``; release times of sticking phases are located the
   same way on the net moment.
5. **Jump.**  The state is advanced exactly to the crossing by one RK4 substep,
   the model's jump map (``event``) is applied with the surface coordinate snapped
   onto the surface, the new first stage is evaluated, and the rest of the step is
   integrated in the new mode.  Capsize ends the run with the located time.
6. **Bounded work.**  More than ``max_events`` events in one step end in sticking
   where the moment presses into the barrier and otherwise stop the run (status
   ``event_overflow``): work per run <= steps x events x Brent iterations.
"""
