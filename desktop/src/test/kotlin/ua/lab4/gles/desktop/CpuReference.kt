package ua.lab4.gles.desktop

import kotlin.math.abs
import kotlin.math.roundToLong
import org.joml.Matrix4d
import org.joml.Matrix4fc
import org.joml.Vector3d
import org.joml.Vector3fc
import org.joml.Vector4d
import ua.lab4.gles.engine.lighting.LightSet
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingModel
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.lighting.ShadingRate
import ua.lab4.gles.engine.render.LightingRenderer

/**
 * An independent CPU picture of a scene, without the GPU: for every pixel centre a ray is cast with the scene's
 * view and projection, intersected (double precision, Möller–Trumbore) with every front-facing triangle of the
 * mesh builder's output placed by the given model matrices, and shaded with [LightingModel] at the hit point (per
 * vertex: at the triangle's corners, interpolated).
 * Back faces are skipped as GL culls them (clockwise front faces). [faceIds] tells which flat face each pixel
 * shows (-1 = background), so tests can leave out silhouette pixels.
 */
class CpuReference(
    private val width: Int,
    private val height: Int,
    view: Matrix4fc,
    projection: Matrix4fc,
    private val eye: Vector3fc,
    lights: LightSet,
    private val lighting: Lighting
) {
    /** One object: vertices in VertexLayout, object -> world, surface colour. */
    class Item(val vertices: FloatArray, val model: Matrix4fc, val color: Vector3fc)

    private class Triangle(
        val a: Vector3d,
        val b: Vector3d,
        val c: Vector3d,
        val normal: Vector3d,
        val item: Int,
        val face: Int
    )

    /** A copy: the scene's own set changes as it is read. */
    private val lights = LightSet().set(lights)
    private val reading = ProbeReading()

    /** The formula at [p] with every light: Σ_j as the shader sums it (one light: the assignment's formula). */
    private fun formula(p: Vector3d, normal: Vector3d, e: Vector3d, surface: Vector3fc): Vector3d =
        Vector3d(LightingModel.evaluateAll(lighting, p, normal, lights, e, surface, reading).color)

    private val inverseViewProjection = Matrix4d(projection).mul(Matrix4d(view)).invert()

    /** 0xRRGGBB per pixel, top row first. */
    lateinit var pixels: IntArray
        private set

    /** Which flat face each pixel shows, or -1 for the background. */
    lateinit var faceIds: IntArray
        private set

    /** Which item (index into the list given to [render]) each pixel shows, or -1 for the background. */
    lateinit var itemIds: IntArray
        private set

    fun render(items: List<Item>): CpuReference {
        val triangles = triangles(items)
        pixels = IntArray(width * height)
        faceIds = IntArray(width * height) { -1 }
        itemIds = IntArray(width * height) { -1 }
        val origin = Vector3d()
        val direction = Vector3d()
        val background = LightingRenderer.BACKGROUND.map { LightingModel.toByte(it.toDouble()) }
        val backgroundPixel = (background[0] shl 16) or (background[1] shl 8) or background[2]
        for (y in 0 until height) {
            for (x in 0 until width) {
                ray(x, y, origin, direction)
                var best = Double.MAX_VALUE
                var hit: Triangle? = null
                for (t in triangles) {
                    if (t.normal.dot(direction) >= 0.0) continue // back face: culled
                    val d = intersect(origin, direction, t)
                    if (d > 0.0 && d < best) {
                        best = d
                        hit = t
                    }
                }
                val i = y * width + x
                if (hit == null) {
                    pixels[i] = backgroundPixel
                } else {
                    val point = Vector3d(direction).mul(best).add(origin)
                    val c = shade(hit, point, items[hit.item].color)
                    pixels[i] =
                        (LightingModel.toByte(c.x) shl 16) or (LightingModel.toByte(c.y) shl 8) or
                        LightingModel.toByte(c.z)
                    faceIds[i] = hit.face
                    itemIds[i] = hit.item
                }
            }
        }
        return this
    }

    /**
     * The colour at [point] of triangle [t]: the formula there (per fragment), or per vertex the formula at the
     * three corners blended by [point]'s barycentric weights in world space — what GL's perspective-correct
     * interpolation of the vertex shader's colour gives.
     */
    private fun shade(t: Triangle, point: Vector3d, surface: Vector3fc): Vector3d {
        val e = Vector3d(eye)
        if (lighting.variant.shading != ShadingRate.PER_VERTEX) {
            return formula(point, t.normal, e, surface)
        }
        val e1 = Vector3d(t.b).sub(t.a)
        val e2 = Vector3d(t.c).sub(t.a)
        val p = Vector3d(point).sub(t.a)
        val d00 = e1.dot(e1)
        val d01 = e1.dot(e2)
        val d11 = e2.dot(e2)
        val d20 = p.dot(e1)
        val d21 = p.dot(e2)
        val denominator = d00 * d11 - d01 * d01
        val wb = (d11 * d20 - d01 * d21) / denominator
        val wc = (d00 * d21 - d01 * d20) / denominator
        val wa = 1.0 - wb - wc
        return formula(t.a, t.normal, e, surface).mul(wa)
            .add(formula(t.b, t.normal, e, surface).mul(wb))
            .add(formula(t.c, t.normal, e, surface).mul(wc))
    }

    /** The world-space ray through the centre of pixel ([x], [y]), y from the top. */
    private fun ray(x: Int, y: Int, origin: Vector3d, direction: Vector3d) {
        val ndcX = 2.0 * (x + 0.5) / width - 1.0
        val ndcY = 1.0 - 2.0 * (y + 0.5) / height
        val near = inverseViewProjection.transform(Vector4d(ndcX, ndcY, -1.0, 1.0))
        val far = inverseViewProjection.transform(Vector4d(ndcX, ndcY, 1.0, 1.0))
        origin.set(near.x / near.w, near.y / near.w, near.z / near.w)
        direction.set(far.x / far.w, far.y / far.w, far.z / far.w).sub(origin).normalize()
    }

    private fun triangles(items: List<Item>): List<Triangle> {
        val faces = HashMap<String, Int>()
        return items.flatMapIndexed { index, item ->
            val model = Matrix4d(item.model)
            val v = item.vertices
            (0 until v.size / 18).map { t ->
                val p = (0 until 3).map { k ->
                    val o = t * 18 + k * 6
                    model.transformPosition(Vector3d(v[o].toDouble(), v[o + 1].toDouble(), v[o + 2].toDouble()))
                }
                val normal = Vector3d(p[2]).sub(p[0]).cross(Vector3d(p[1]).sub(p[0])).normalize() // the assignment's N
                val plane = normal.dot(p[0])
                fun q(d: Double) = (d * 1e4).roundToLong()
                val key = "$index:${q(normal.x)},${q(normal.y)},${q(normal.z)},${q(plane)}"
                Triangle(p[0], p[1], p[2], normal, index, faces.getOrPut(key) { faces.size })
            }
        }
    }

    private fun intersect(origin: Vector3d, direction: Vector3d, t: Triangle): Double {
        val e1x = t.b.x - t.a.x
        val e1y = t.b.y - t.a.y
        val e1z = t.b.z - t.a.z
        val e2x = t.c.x - t.a.x
        val e2y = t.c.y - t.a.y
        val e2z = t.c.z - t.a.z
        val px = direction.y * e2z - direction.z * e2y
        val py = direction.z * e2x - direction.x * e2z
        val pz = direction.x * e2y - direction.y * e2x
        val det = e1x * px + e1y * py + e1z * pz
        if (abs(det) < 1e-12) return -1.0
        val inv = 1.0 / det
        val sx = origin.x - t.a.x
        val sy = origin.y - t.a.y
        val sz = origin.z - t.a.z
        val u = (sx * px + sy * py + sz * pz) * inv
        if (u < 0.0 || u > 1.0) return -1.0
        val qx = sy * e1z - sz * e1y
        val qy = sz * e1x - sx * e1z
        val qz = sx * e1y - sy * e1x
        val w = (direction.x * qx + direction.y * qy + direction.z * qz) * inv
        if (w < 0.0 || u + w > 1.0) return -1.0
        return (e2x * qx + e2y * qy + e2z * qz) * inv
    }

    /** True when pixel ([x], [y]) or a neighbour within 1 px shows another face (or the background). */
    fun nearSilhouette(x: Int, y: Int): Boolean {
        val id = faceIds[y * width + x]
        for (dy in -1..1) {
            for (dx in -1..1) {
                val nx = x + dx
                val ny = y + dy
                if (nx !in 0 until width || ny !in 0 until height) continue
                if (faceIds[ny * width + nx] != id) return true
            }
        }
        return false
    }
}
