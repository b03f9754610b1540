int32 duration_ms
Costs costs
