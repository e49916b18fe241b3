entries: {menu: 1}
