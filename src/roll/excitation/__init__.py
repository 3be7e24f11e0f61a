"""Excitation: the forcing F(tau) of eq. 3.3 beyond sin(nu tau) (issue 20, foundation).

Modules, one concept each:

* :mod:`~roll.excitation.spectrum` - the one-sided target spectrum S_F(nu)
  (:class:`ForcingSpectrum`: JONSWAP-shaped in nu, Pierson-Moskowitz, or the
  wave-slope spectrum of a dimensional JONSWAP sea, :func:`from_sea_state`);
* :mod:`~roll.excitation.seeding` - one SeedSequence per trajectory and stream;
* :mod:`~roll.excitation.realisation` - random-phase realisations on the frequency
  grid of a record at least as long as the run: components, the exact sum, the
  half-step forcing table (one inverse FFT), its interpolation inside a step and the
  error bound;
* :mod:`~roll.excitation.ice` - Poisson ice impulses (arrival times, jumps J of q');
* :mod:`~roll.excitation.averaging` - stochastic averaging of the energy and the
  mean first-passage time to the capsize energy (the Monte Carlo reference).

The excitation contract (what a kernel needs; docs/random_seas.md has the reasons):

1. Grid.  A run of ``n_steps`` RK4 steps of size h = T_ref / N (T_ref = 2 pi / nu_p
   for a sea, 2 pi / nu for the harmonic forcing; N steps per period) takes F on the
   half-step grid tau_j = j h / 2, j = 0 .. M - 1, one whole period of the record per
   trajectory (:func:`realisation.forcing_table`, shape (n, M), M >= 2 n_steps + 1,
   float64).  Step n uses F[2n], F[2n+1], F[2n+2] (start, middle, end), as the sine
   table does today.  Tables of many trajectories come in chunks
   (:func:`realisation.iter_forcing_tables`) so memory stays chunk x M x 8 bytes.
2. Reproducibility.  Trajectory i's forcing depends only on (spectrum, seed, i, the record):
   SeedSequence(seed).spawn(n)[i] (any n > i), child 0 for the sea and child 1 for
   ice, never on chunk, lane or thread.
3. Inside a step at an event (Brent's substep theta in (0, h]) F at
   tau_n + theta / 2 and tau_n + theta is the 11-point Lagrange interpolant of the
   periodic table (:func:`realisation.interpolate_table`; the kernels' numba twin is
   :func:`roll.integrate.forcing.table_value`), exact at the grid values, with
   |error| <= 4805 (h/2)^11 / 11! sum_k amp_k nu_k^11
   (:func:`realisation.interpolation_bound`; 1e-15 at N = 128 for the seas used);
   :func:`realisation.forcing_at` (K cosines) is the exact reference.
4. Ice.  Impulses arrive at times t_m (:func:`ice.arrivals`) that are not on the grid:
   a kernel ends the step at t_m (a forced event, like an impact), applies
   q' -> q' + J_m and goes on; the table is unchanged.
"""
