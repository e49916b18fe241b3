idle: {usecase: charge, when: "battery_level >= 0x10"}
