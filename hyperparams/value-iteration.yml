# value-iteration (exact, zoo/tabular.py): solves each grid world from its P and R tables.

mine-field: {}
maze: {}
grid-2x2: {}
chain: {}
coin-loop: {}
