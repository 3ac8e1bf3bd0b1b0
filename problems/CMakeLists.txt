# invoc_problems: see DESIGN.md
