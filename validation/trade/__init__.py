"""The speed/accuracy trade study: its scenes, measures, ensemble statistics, presets and report section."""
