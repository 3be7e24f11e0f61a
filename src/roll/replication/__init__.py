"""The replication layer: the claims registry and the regime claims of the thesis."""
