package ua.lab4.gles.engine.scene

import kotlin.math.abs
import org.joml.Matrix4d
import org.joml.Matrix4fc
import org.joml.Vector3d
import org.joml.Vector3f
import org.joml.Vector4d
import ua.lab4.gles.engine.geometry.VertexLayout

/**
 * Finds the surface point under a screen point: the ray through it (via the inverse view-projection, double
 * precision) against every front-facing triangle of a scene's objects, in each object's own coordinates
 * (Möller–Trumbore), nearest hit wins — what the GPU shows at that pixel, since back faces are culled and the depth
 * test keeps the nearest. Writes the hit into a [VectorProbe]. Screen points are pixels, origin top-left; a pixel's
 * centre is (x + 0.5, y + 0.5). Scratch objects are reused; allocation-free. GL thread only.
 */
internal class SurfacePicker {
    private val inverse = Matrix4d()
    private val toObject = Matrix4d()
    private val near = Vector4d()
    private val far = Vector4d()
    private val origin = Vector3d()
    private val direction = Vector3d()
    private val localOrigin = Vector3d()
    private val localDirection = Vector3d()
    private val hitPoint = Vector3f()
    private val hitNormal = Vector3f()
    private val triangle = MeshTriangle()

    /**
     * Places [scene]'s probe on the surface under ([x], [y]) of a [width] × [height] view seen through
     * [viewProjection]; returns false (the probe unchanged) when the ray meets no object or the input is not finite.
     */
    @Suppress("LongParameterList")
    fun pick(scene: Scene, viewProjection: Matrix4fc, x: Float, y: Float, width: Int, height: Int): Boolean {
        if (!x.isFinite() || !y.isFinite() || width <= 0 || height <= 0) return false
        inverse.set(viewProjection).invert()
        val ndcX = 2.0 * x / width - 1.0
        val ndcY = 1.0 - 2.0 * y / height
        inverse.transform(near.set(ndcX, ndcY, -1.0, 1.0))
        inverse.transform(far.set(ndcX, ndcY, 1.0, 1.0))
        origin.set(near.x / near.w, near.y / near.w, near.z / near.w)
        direction.set(far.x / far.w, far.y / far.w, far.z / far.w).sub(origin)
        if (!origin.isFinite || !direction.isFinite) return false
        var best = Double.MAX_VALUE
        var bestObject = -1
        val objects = scene.objects
        for (index in objects.indices) { // indices, not withIndex(): no iterator per pick
            val obj = objects[index]
            toObject.set(obj.model).invert()
            toObject.transformPosition(origin, localOrigin)
            toObject.transformDirection(direction, localDirection)
            val v = obj.vertices
            var t = 0
            while (t + MeshTriangle.FLOATS <= v.size) {
                val d = triangle.intersect(v, t)
                if (d > 0.0 && d < best) {
                    best = d
                    bestObject = index
                    hitPoint.set(
                        localOrigin.x + d * localDirection.x,
                        localOrigin.y + d * localDirection.y,
                        localOrigin.z + d * localDirection.z
                    )
                    hitNormal.set(v[t + NORMAL], v[t + NORMAL + 1], v[t + NORMAL + 2])
                }
                t += MeshTriangle.FLOATS
            }
        }
        if (bestObject < 0) return false
        scene.probe.place(bestObject, hitPoint, hitNormal)
        return true
    }

    /** Ray parameter of the hit with the front face of the triangle at [o] in [v], or -1. */
    @Suppress("ReturnCount")
    private fun MeshTriangle.intersect(v: FloatArray, o: Int): Double {
        val dx = localDirection.x
        val dy = localDirection.y
        val dz = localDirection.z
        readNormal(v, o)
        if (normal.x * dx + normal.y * dy + normal.z * dz >= 0.0) return -1.0 // culled
        readCorners(v, o)
        val px = dy * e2.z - dz * e2.y
        val py = dz * e2.x - dx * e2.z
        val pz = dx * e2.y - dy * e2.x
        val det = e1.x * px + e1.y * py + e1.z * pz
        if (abs(det) < DET_EPSILON) return -1.0
        val inv = 1.0 / det
        val sx = localOrigin.x - a.x
        val sy = localOrigin.y - a.y
        val sz = localOrigin.z - a.z
        val u = (sx * px + sy * py + sz * pz) * inv
        if (u < 0.0 || u > 1.0) return -1.0
        val qx = sy * e1.z - sz * e1.y
        val qy = sz * e1.x - sx * e1.z
        val qz = sx * e1.y - sy * e1.x
        val w = (dx * qx + dy * qy + dz * qz) * inv
        if (w < 0.0 || u + w > 1.0) return -1.0
        return (e2.x * qx + e2.y * qy + e2.z * qz) * inv
    }

    private companion object {
        const val NORMAL = VertexLayout.NORMAL_OFFSET_FLOATS
        const val DET_EPSILON = 1e-15
    }
}
