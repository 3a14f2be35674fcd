# A requirement file for --requirements: the two wet FMVSS 105 cases only.
requirements:
  - { name: wet-gvwr, load: gvwr, mu: 0.30, decel: 8 ft/s^2 }
  - { name: wet-lightly-loaded, load: lightly_loaded, mu: 0.30, decel: 8 ft/s^2 }
