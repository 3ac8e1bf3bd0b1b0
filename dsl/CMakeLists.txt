# invoc_dsl: see DESIGN.md
