"""Integration: RK4 stages, event location, the scalar kernel, the lane kernel, batches and trajectories."""
