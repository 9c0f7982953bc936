package ua.lab4.gles.engine.input

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.camera.FlightCamera

class FlightControllerTest {
    private fun controller() = FlightController(FlightCamera(Vector3f(0f, 0f, 10f)))

    @Test
    fun `one finger across the whole width turns by the yaw speed`() {
        val c = controller()
        c.touch(0f, 500f, 1, 1000, 2000)
        c.touch(1000f, 500f, 1, 1000, 2000)
        assertEquals(120f, c.camera.yaw, 1e-4f)
        assertEquals(Vector3f(0f, 0f, 10f), Vector3f(c.camera.eye), "turning does not move")
    }

    @Test
    fun `one finger up flies forward along the view direction`() {
        val c = controller()
        c.touch(500f, 1000f, 1, 1000, 2000)
        c.touch(500f, 500f, 1, 1000, 2000) // a quarter of the height up
        assertEquals(10f - 2.5f, c.camera.eye.z(), 1e-4f)
    }

    @Test
    fun `two fingers up pitch the nose up, then forward climbs`() {
        val c = controller()
        c.touch(500f, 1000f, 2, 1000, 2000)
        c.touch(500f, 0f, 2, 1000, 2000) // half the height: 45 degrees
        assertEquals(45f, c.camera.pitch, 1e-4f)
        c.touch(500f, 1000f, 0, 1000, 2000)
        c.touch(500f, 1000f, 1, 1000, 2000)
        c.touch(500f, 800f, 1, 1000, 2000) // 1 unit forward
        assertEquals(Math.sin(Math.PI / 4).toFloat(), c.camera.eye.y(), 1e-4f)
    }

    @Test
    fun `the same swipe does the same on every screen size`() {
        val small = controller()
        val big = controller()
        small.touch(100f, 400f, 1, 480, 800)
        small.touch(220f, 300f, 1, 480, 800)
        big.touch(250f, 1000f, 1, 1200, 2000)
        big.touch(550f, 750f, 1, 1200, 2000)
        assertEquals(small.camera.yaw, big.camera.yaw, 1e-4f)
        assertEquals(Vector3f(small.camera.eye), Vector3f(big.camera.eye))
    }

    @Test
    fun `changing the number of fingers never moves the camera`() {
        val c = controller()
        c.touch(100f, 100f, 1, 1000, 2000)
        assertFalse(c.touch(900f, 1900f, 2, 1000, 2000))
        assertFalse(c.touch(300f, 300f, 1, 1000, 2000))
        assertFalse(c.touch(0f, 0f, 0, 1000, 2000))
        assertEquals(0f, c.camera.yaw)
        assertEquals(0f, c.camera.pitch)
        assertEquals(Vector3f(0f, 0f, 10f), Vector3f(c.camera.eye))
    }
}

/** One sample as a scene passes it on; two or more fingers adjust (pitch), as [GestureRouter] decides off the strip. */
private fun FlightController.touch(x: Float, y: Float, pointers: Int, width: Int, height: Int): Boolean =
    touch(TouchInput().set(x, y, pointers, pointers >= 2, width, height))
