stylc: 1
name: "café — 🎨"
layers: [ { behavior: silhouette } ]
