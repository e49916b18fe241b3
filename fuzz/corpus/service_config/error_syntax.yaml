usecases: {announcer: {priority: 5}
