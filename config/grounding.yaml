# Verification, search and selection settings of one grounding round.
semantic:
  min_detection_score: 0.30   # detections below this confidence are not candidates
selection:
  # score = confidence_weight * mean detection score + margin_weight * mean relative margin
  confidence_weight: 1.0
  margin_weight: 0.5
search:
  max_enumerated: 1000        # valid groundings enumerated before SelectGrounding picks one
  max_nodes: 2000000          # assignments one search may try (about 0.3 s) before it gives up undecided
failure_reason:
  conflict_search_budget: 5000  # subset searches for the smallest conflicting role set
