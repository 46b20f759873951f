"""Training and evaluation for quad_gym: PPO (stable-baselines3) and baseline comparison.

* :mod:`train.ppo`: ``train(TrainArgs)``, the SB3 PPO run.
* :mod:`train.config`: configs: finding, loading, merging, checking their keys.
* :mod:`train.policy`: policy files (``save_policy``, ``load_policy(path)``), ``Policy``.
* :mod:`train.interface`: what the policy network sees and how its actions reach the env.
* :mod:`train.evaluate`: open-loop vs geometric vs learned over seeded scenarios.
* :mod:`train.report`: markdown tables and plots of the evaluation.
* :mod:`train.video`: a policy's flight as a video (``python -m train render``).

Command line: ``python -m train --help`` (see docs/training.md).
"""
