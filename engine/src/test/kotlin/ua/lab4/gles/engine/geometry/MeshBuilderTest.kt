package ua.lab4.gles.engine.geometry

import kotlin.math.abs
import net.jqwik.api.ForAll
import net.jqwik.api.Property
import net.jqwik.api.constraints.FloatRange
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows

class MeshBuilderTest {
    private fun normals(vertices: FloatArray) = (0 until vertices.size / 6).map { i ->
        Vector3f(vertices[i * 6 + 3], vertices[i * 6 + 4], vertices[i * 6 + 5])
    }

    private fun positions(vertices: FloatArray) = (0 until vertices.size / 6).map { i ->
        Vector3f(vertices[i * 6], vertices[i * 6 + 1], vertices[i * 6 + 2])
    }

    /** For each triangle: is its normal pointing away from [center]? */
    private fun assertOutward(vertices: FloatArray, center: Vector3f) {
        val p = positions(vertices)
        val n = normals(vertices)
        for (t in 0 until p.size / 3) {
            val centroid = Vector3f(p[3 * t]).add(p[3 * t + 1]).add(p[3 * t + 2]).div(3f)
            val outward = centroid.sub(center)
            assertTrue(n[3 * t].dot(outward) > 0f, "triangle $t normal ${n[3 * t]} points inward")
        }
    }

    @Test
    fun `clockwise triangle seen from above gets the up normal of the assignment's formula`() {
        // Seen from +y (screen up = -z, right = +x): origin -> up -> right is clockwise.
        val v = MeshBuilder().triangle(Vector3f(0f, 0f, 0f), Vector3f(0f, 0f, -1f), Vector3f(1f, 0f, 0f)).build()
        assertEquals(18, v.size)
        for (n in normals(v)) assertTrue(n.equals(Vector3f(0f, 1f, 0f), 1e-7f), "normal \$n")
    }

    @Test
    fun `counts match the shapes`() {
        assertEquals(6, MeshBuilder().face(Vector3f(), Vector3f(1f, 0f, 0f), Vector3f(0f, 1f, 0f)).vertexCount)
        assertEquals(36, MeshBuilder().cube(Vector3f(), 1f).vertexCount)
        assertEquals(18, MeshBuilder().pyramid(Vector3f(), 1f, 2f).vertexCount)
        for (n in listOf(1, 3, 8)) {
            val both = MeshBuilder().chessboard(n, 4f, 0f, 0).chessboard(n, 4f, 0f, 1).vertexCount
            assertEquals(6 * n * n, both, "chessboard $n x $n")
        }
    }

    @Test
    fun `every normal is unit length`() {
        val all = MeshBuilder().cube(Vector3f(1f, 2f, 3f), 0.5f).pyramid(Vector3f(), 0.7f, 1.3f)
            .chessboard(4, 2f, 0f, 0).build()
        for (n in normals(all)) assertEquals(1f, n.length(), 1e-6f)
    }

    @Test
    fun `cube normals point outward on all six faces`() {
        val center = Vector3f(1f, -2f, 0.5f)
        val cube = MeshBuilder().cube(center, 0.5f).build()
        assertOutward(cube, center)
        val axes = normals(cube).map { listOf(it.x, it.y, it.z).map { c -> Math.round(c) } }.toSet()
        assertEquals(6, axes.size, "six distinct face normals: $axes")
    }

    @Test
    fun `pyramid normals point outward on the four sides and the base`() {
        val base = Vector3f(0f, 0.25f, 0f)
        val pyramid = MeshBuilder().pyramid(base, 0.75f, 1.3f).build()
        // The centroid of a square pyramid is a quarter of the height above the base.
        assertOutward(pyramid, Vector3f(base).add(0f, 1.3f / 4f, 0f))
        val base6 = normals(pyramid).takeLast(6)
        for (n in base6) assertEquals(Vector3f(0f, -1f, 0f), n)
    }

    @Test
    fun `chessboard faces up and alternates colours`() {
        fun squareCenters(parity: Int): Set<Pair<Float, Float>> {
            val p = positions(MeshBuilder().chessboard(2, 2f, 0.5f, parity).build())
            return p.chunked(6).map { sq ->
                sq.map { it.x }.average().toFloat() to sq.map { it.z }.average().toFloat()
            }.toSet()
        }
        assertEquals(setOf(-0.5f to -0.5f, 0.5f to 0.5f), squareCenters(0))
        assertEquals(setOf(0.5f to -0.5f, -0.5f to 0.5f), squareCenters(1))
        for (n in normals(MeshBuilder().chessboard(2, 2f, 0.5f, 1).build())) assertEquals(Vector3f(0f, 1f, 0f), n)
    }

    @Test
    fun `a degenerate triangle is an error naming its vertices`() {
        val e = assertThrows<IllegalArgumentException> {
            MeshBuilder().triangle(Vector3f(0f, 0f, 0f), Vector3f(1f, 1f, 1f), Vector3f(2f, 2f, 2f))
        }
        assertTrue(e.message!!.contains("(2.0, 2.0, 2.0)"), e.message)
        assertThrows<IllegalArgumentException> {
            MeshBuilder().triangle(Vector3f(1f, 0f, 0f), Vector3f(1f, 0f, 0f), Vector3f(0f, 1f, 0f))
        }
    }

    @Test
    fun `a zero or NaN normal is an error and adds nothing`() {
        val builder = MeshBuilder()
        val e = assertThrows<IllegalArgumentException> { builder.vertex(1f, 2f, 3f, 0f, 0f, 0f) }
        assertTrue(e.message!!.contains("(1.0, 2.0, 3.0)"), e.message)
        assertThrows<IllegalArgumentException> { builder.vertex(1f, 2f, 3f, Float.NaN, 1f, 0f) }
        assertEquals(0, builder.vertexCount)
    }

    @Property
    fun `the normal is perpendicular to both edges and opposite to e1 x e2`(
        @ForAll @FloatRange(min = -10f, max = 10f) ax: Float,
        @ForAll @FloatRange(min = -10f, max = 10f) ay: Float,
        @ForAll @FloatRange(min = -10f, max = 10f) bx: Float,
        @ForAll @FloatRange(min = -10f, max = 10f) bz: Float,
        @ForAll @FloatRange(min = -10f, max = 10f) cy: Float,
        @ForAll @FloatRange(min = -10f, max = 10f) cz: Float
    ) {
        val p1 = Vector3f(ax, ay, 0f)
        val p2 = Vector3f(bx, 0f, bz)
        val p3 = Vector3f(0f, cy, cz)
        val e1 = Vector3f(p2).sub(p1)
        val e2 = Vector3f(p3).sub(p1)
        val cross = Vector3f(e1).cross(e2)
        if (cross.length() < 1e-2f * e1.length() * e2.length() || cross.length() < 1e-3f) return
        val n = MeshBuilder.triangleNormal(p1, p2, p3)
        assertTrue(abs(n.dot(e1)) <= 1e-3f * n.length() * e1.length() + 1e-4f)
        assertTrue(abs(n.dot(e2)) <= 1e-3f * n.length() * e2.length() + 1e-4f)
        assertTrue(n.dot(cross) < 0f, "assignment normal = (p3-p1) x (p2-p1)")
    }
}
