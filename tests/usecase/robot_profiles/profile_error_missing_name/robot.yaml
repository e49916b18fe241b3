description: nameless
