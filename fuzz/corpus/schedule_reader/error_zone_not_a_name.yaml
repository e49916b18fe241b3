timezone: [UTC]
