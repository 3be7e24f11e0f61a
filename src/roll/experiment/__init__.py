"""Thesis chapter 5: the experimental model, its identification and predictions.

==========  ==================================================================
theory      identification formulas (eqs. 5.1-5.9, 5.19-5.23) and the thesis's
            inputs, printed values and reported responses
model       the dimensional model's parameters and wave excitation (eq. 5.12)
kernel      its event-driven RK4 kernel (Ivanov and direct forms)
simulate    one run of the kernel, and the run as a dataset
records     reading a record: peaks, steady extremes, sticking, scalograms
study       calibration, predictions, sensitivity, free decay (Secs. 5.4-5.5)
tables      the identification, predictions and sensitivity tables
==========  ==================================================================

The config layer of the workflow stage is :mod:`roll.pipeline.experiment`, the
figures :mod:`roll.plots.experiment`.
"""
