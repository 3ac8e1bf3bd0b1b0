# invoc_solvers: see DESIGN.md
