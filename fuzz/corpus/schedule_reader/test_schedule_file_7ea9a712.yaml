timezone: Mars/Olympus
