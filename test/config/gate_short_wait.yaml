# the start gate gives a kick request up after 0.1 s of waiting (issue 13: the give-up path of
# experiment_gate_push_sway_gives_up; the default waits up to 2.5 s)
gate: {max_wait_s: 0.1}
