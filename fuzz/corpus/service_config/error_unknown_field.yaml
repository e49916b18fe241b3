usecases:
  announcer: {colour: red}
