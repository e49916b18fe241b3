idle: {problem: charge}
