namespace BvhAnimator.Internal;

/// <summary>One root's skinned bone mesh: its mesh data and the accessors that hold it.</summary>
internal sealed record GltfSkinnedMesh(int First, int Count, GltfBoneMesh Mesh, int Positions, int Normals, int Joints, int Weights, int InverseBindMatrices);
