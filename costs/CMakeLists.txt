# invoc_costs: see DESIGN.md
