"""From rig data to a config: identification with the model's own regressors (issue 9).

- `logs`: the three CSV log formats (static muscle test, valve flow test, rig log), read strictly;
- `experiments`: the identification experiments (`pmpm-codegen excite`): the bench tests simulated
  on the plant, and the rig excitation (a multisine inside the workspace and the valve limits) run
  on the simulated rig or written as the firmware's reference program;
- `fit`: least squares on the regressors exported from the SymPy model
  (export.functions.identification_table), confidence intervals, identifiability, the proposed
  projection bounds, and the config it writes (`pmpm-codegen identify`).
"""
