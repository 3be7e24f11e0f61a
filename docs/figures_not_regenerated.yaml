# Thesis figures of chapters 3-5 that roll does not regenerate, and why.
#
# Every figure of thesis chapters 3-5 (``chapters``: how many each chapter has, from the
# thesis's captions) is either drawn by a figure entry of config/config.yaml (its
# ``thesis:`` number) or listed here with the reason it is not - never both.  The
# report's table results/tables/thesis_figures.csv (rule figure_list,
# roll.replication.figure_list) is made from the config and this file, and
# tests/replication/test_figure_list.py checks the rule above for config/config.yaml.
# A figure that roll starts to draw leaves this file in the same change.
#
# caption: the thesis caption, shortened; reason: one line, why no computation of
# roll can draw it (a schematic, a photograph, or a measured record that the thesis
# does not print).  notes: one line for a figure roll draws but not as the thesis did
# (the model's prediction where the thesis shows a measurement); its caption says more.
chapters: {3: 25, 4: 54, 5: 32}
notes:
  "5.13": &predicted the model's prediction in place of the measured records, which are not printed
  "5.14": *predicted
  "5.15": *predicted
  "5.17": *predicted
  "5.18": *predicted
  "5.19": *predicted
  "5.20": *predicted
  "5.22": *predicted
  "5.23": *predicted
  "5.24": *predicted
  "5.25": *predicted
  "5.28": the predicted free decays in place of the measured record, which is not printed
  "5.29": the fitted curve (eq. 5.23) and the predicted impacts; the measured scatter is not printed
figures:
  "3.1":
    caption: Schematic diagram of one-sided barrier impact with ship in roll oscillation
    reason: schematic drawing (ship, barrier, roll angle); no computed quantity
  "4.1":
    caption: Schematic diagram of one-sided ice barrier inelastic impact with ship in roll oscillation
    reason: schematic drawing (ship, ice barrier, velocities before and after impact); no computed quantity
  "5.1":
    caption: The ship model used in the experiments and its dimensions (mm)
    reason: photograph and drawing of the physical model; its measured inputs are in results/tables/experiment_identification.csv
  "5.2":
    caption: Inclination experiment to determine the metacentric height
    reason: sketch of the inclining test; eq. 5.1 (GM) is computed in results/tables/experiment_identification.csv
  "5.3":
    caption: Determination of the vertical position of center of gravity of the ship model
    reason: sketch of the pendulum test; eqs. 5.4-5.7 (DG, KG) are computed in results/tables/experiment_identification.csv
  "5.4":
    caption: Determination of the longitudinal position of the center of gravity of the ship model
    reason: sketch of the knife-edge test; eq. 5.8 (x_G) is computed in results/tables/experiment_identification.csv
  "5.5":
    caption: Block diagram showing the experiment layout
    reason: block diagram of the apparatus; no computed quantity
  "5.6":
    caption: A front view of the towing tank (tank, wave absorber, wave maker)
    reason: photograph of the apparatus
  "5.7":
    caption: The ship model with the axle about which it rolls against the one-sided barrier
    reason: photograph of the apparatus
  "5.8":
    caption: A side view of the towing tank (wave maker, resistive-type wave gauge)
    reason: photograph of the apparatus
  "5.9":
    caption: Calibration curve of the magnetic angle sensor
    reason: instrument calibration; its measured points are not printed and its fit (eq. 5.10, phi = 18 V) converts volts that roll never reads
  "5.10":
    caption: Schematic diagram for the electric circuit of the resistive-type wave gauge
    reason: circuit diagram of the instrument; no computed quantity
  "5.11":
    caption: Calibration curve of the wave gauge
    reason: instrument calibration; its measured points are not printed and its fit (eq. 5.11) converts volts that roll never reads
  "5.12":
    caption: "Free surface wave at motor speed N_m = 2.4 rad/s: (a) record, (b) few cycles, (c) FFT"
    reason: measured wave-gauge record, not printed (only its principal frequency 4.8 rad/s and "two major frequencies"); roll's wave moment is one harmonic at 2 N_m whose amplitude is calibrated to the 112 deg free span (see fig5_13), not this record
  "5.16":
    caption: "Free surface wave at motor speed N_m = 2.8 rad/s: (a) record, (b) few cycles, (c) FFT"
    reason: measured wave-gauge record, not printed (only its principal frequency 5.6 rad/s); roll uses the one calibrated harmonic at 2 N_m (see fig5_17)
  "5.21":
    caption: "Free surface wave at motor speed N_m = 2.2 rad/s: (a) record, (b) few cycles, (c) FFT"
    reason: measured wave-gauge record, not printed (only its principal frequency 4.4 rad/s and "three major frequencies"); roll uses the one calibrated harmonic at 2 N_m (see fig5_22)
  "5.30":
    caption: "FFT of excitation waves: experimental record and Fourier series representation"
    reason: both curves come from the measured wave record of Fig. 5.12, and the fitted amplitudes, frequencies and phases (h_i, Omega_i, eps_i) are not printed
  "5.31":
    caption: "Measured and predicted time histories, N_m = 2.4 rad/s, barrier positions"
    reason: the measured records are not printed; the predicted half (same N_m and barriers) is fig5_13, and the only printed measured values (free span -54 to 58 deg; 46 deg at -40 deg, 22 deg at -10 deg) are set against the prediction in fig5_26 and results/tables/experiment_predictions.csv
  "5.32":
    caption: "Measured and predicted FFT of the responses of Fig. 5.31"
    reason: the measured spectra are not printed; the predicted spectra (same N_m and barriers) are fig5_14
