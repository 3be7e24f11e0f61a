"""Thesis chapter 5: the experimental model, its identification and predictions."""
