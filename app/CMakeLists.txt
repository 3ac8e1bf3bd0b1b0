# invoc_app: see DESIGN.md
