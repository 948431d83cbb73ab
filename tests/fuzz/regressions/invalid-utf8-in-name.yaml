stylc: 1
name: ý
layers: [ { behavior: silhouette } ]
