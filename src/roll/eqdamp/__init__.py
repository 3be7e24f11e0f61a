"""Thesis section 4.5: equivalent viscous damping of the impact loss."""
