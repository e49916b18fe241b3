timezone: UTC
entry: []
