usecases:
  videocall: {estimate: 20m}
