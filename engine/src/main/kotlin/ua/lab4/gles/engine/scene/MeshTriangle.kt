package ua.lab4.gles.engine.scene

import org.joml.Vector3d
import ua.lab4.gles.engine.geometry.VertexLayout

/**
 * One triangle of a [VertexLayout] vertex array (object coordinates), read into doubles for the surface tests
 * ([SurfacePicker], [OnSurface]): its face [normal] (the stored normal of its first vertex: every vertex of a flat
 * triangle carries it), its first corner [a], and its edges [e1] = b − a and [e2] = c − a. The triangle at float
 * offset `o` is `vertices[o until o + FLOATS]`. Mutable scratch, reused by its owner: allocation-free; not
 * thread-safe.
 */
internal class MeshTriangle {
    val normal: Vector3d = Vector3d()
    val a: Vector3d = Vector3d()
    val e1: Vector3d = Vector3d()
    val e2: Vector3d = Vector3d()

    /** Reads the face normal of the triangle at [o] (cheap: what a culling test needs first). */
    fun readNormal(vertices: FloatArray, o: Int) {
        val n = o + NORMAL
        normal.set(vertices[n].toDouble(), vertices[n + 1].toDouble(), vertices[n + 2].toDouble())
    }

    /** Reads the corner [a] and the edges [e1], [e2] of the triangle at [o]. */
    fun readCorners(vertices: FloatArray, o: Int) {
        a.set(vertices[o].toDouble(), vertices[o + 1].toDouble(), vertices[o + 2].toDouble())
        val b = o + VERTEX
        val c = o + 2 * VERTEX
        e1.set(vertices[b] - a.x, vertices[b + 1] - a.y, vertices[b + 2] - a.z)
        e2.set(vertices[c] - a.x, vertices[c + 1] - a.y, vertices[c + 2] - a.z)
    }

    companion object {
        private const val VERTEX = VertexLayout.FLOATS_PER_VERTEX
        private const val NORMAL = VertexLayout.NORMAL_OFFSET_FLOATS

        /** Floats a triangle takes in the array. */
        const val FLOATS: Int = 3 * VERTEX
    }
}
