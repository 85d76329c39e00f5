# The FM-spec client (fm_spec node). Paths are relative to the config folder.
backend: offline                 # offline (authored specs, deterministic) | openai (any OpenAI-compatible server)

offline:
  specs_dir: specs               # <domain>.yaml in the schema an FM must return
  region_priors: fm/region_priors.yaml

openai:
  endpoint: http://127.0.0.1:8000/v1   # vLLM, llama.cpp server or Ollama (http://127.0.0.1:11434/v1)
  model: Qwen/Qwen3.5-9B
  api_key_env: OPENAI_API_KEY    # the name of the environment variable, never the key
  prompts_dir: prompts
  structured_output: both        # response_format | guided_json | both
  sampling:                      # the checkpoint's published non-thinking settings
    temperature: 0.7
    top_p: 0.8
    top_k: 20
    min_p: 0.0
    presence_penalty: 1.5
  max_tokens_per_call: 8192
  timeout: 120.0                 # seconds per HTTP request
  max_retries: 3                 # on 429, 5xx and transport errors
  backoff_initial: 1.0           # seconds; doubles per retry
  backoff_max: 30.0

budget:                          # per trial (the paper: 15 calls, 24,576 generated tokens)
  max_calls: 15
  max_generated_tokens: 24576

normalization:
  synonyms: fm/predicate_synonyms.yaml
  min_similarity: 0.5            # token overlap needed to map a free-form name
