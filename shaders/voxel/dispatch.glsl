// Compute passes only.
// Flat thread index of a 2-D indirect dispatch (work beyond 65,535 groups wraps into y).
uint threadIndex() {
    return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * kGroupSize + gl_LocalInvocationID.x;
}
