usecases:
  ? {a: 1}
  : {priority: 1}
