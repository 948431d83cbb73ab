# Latin-1 instead of UTF-8: the manifest writer used to throw (internal error).
stylc: 1
name: café
layers: [ { behavior: silhouette } ]
