#version 460
// GLINT_INJECT_WORK's busy work: every invocation runs a fixed chain of dependent
// floating-point steps and stores the result so it is not removed; the host scales the work
// by the number of workgroups. (llvmpipe, lavapipe's compiler, ends a shader invocation's loops
// after 65535 iterations in total, so the work per invocation must stay bounded.)
layout(local_size_x = 8) in;
layout(binding = 0, std430) buffer Sink { float values[]; };

#define STEP x = fract(x * 1.000123 + 0.618034);
#define STEP4 STEP STEP STEP STEP

void main() {
    float x = float(gl_LocalInvocationID.x) * 0.01 + float(gl_WorkGroupID.x) * 1e-4;
    for (uint k = 0u; k < 4096u; ++k) {
        STEP4 STEP4 STEP4 STEP4
    }
    values[gl_LocalInvocationID.x] = x;
}
