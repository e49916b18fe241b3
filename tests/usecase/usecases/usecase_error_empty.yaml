# expect: usecase.empty 1:1 -
