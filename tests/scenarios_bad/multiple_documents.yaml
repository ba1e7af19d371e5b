# expect-error: multiple_documents.yaml:10:1: expected one YAML document, found 2 (separated by ---)
name: multiple_documents
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
---
name: second
