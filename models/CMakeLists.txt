# invoc_models: see DESIGN.md
