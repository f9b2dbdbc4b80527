# resources: scenario presets, data files
