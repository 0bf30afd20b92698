bands: [{name: red, nm: 671}
scene: {tile: [1, 1}
