"""Benchmarks (DESIGN §7–9): run the suite × scene × method × repeat grid on Dask and report on it.

* :mod:`~jointpnp_cli.bench.runner`: the grid, paired seeds, the Dask driver that writes one row per trial;
* :mod:`~jointpnp_cli.bench.worker`: one trial in a child process under a time limit (what a worker runs);
* :mod:`~jointpnp_cli.bench.trials_csv`: ``trials.csv``, append-only and flushed per row;
* :mod:`~jointpnp_cli.bench.scenes`, :mod:`~jointpnp_cli.bench.manifest`: a run folder's scenes and manifest;
* :mod:`~jointpnp_cli.bench.report`, :mod:`~jointpnp_cli.bench.summary_md`, :mod:`~jointpnp_cli.bench.plots`:
  ``summary.csv``, ``paired.csv``, ``summary.md`` and ``plots/``, from the files only;
* :mod:`~jointpnp_cli.bench.stats`: Wilson intervals, exact McNemar; :mod:`~jointpnp_cli.bench.paper`: the
  paper's numbers;
* :mod:`~jointpnp_cli.bench.command`: `pnp benchmark` and `pnp report`.

Nothing is imported here, so that importing a submodule stays cheap (workers import only what they run).
"""
