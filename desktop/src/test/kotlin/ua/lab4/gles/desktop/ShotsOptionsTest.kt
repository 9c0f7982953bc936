package ua.lab4.gles.desktop

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows

class ShotsOptionsTest {
    @Test
    fun `defaults are a portrait phone`() {
        val o = ShotsOptions.parse(emptyArray())
        assertEquals(1080, o.width)
        assertEquals(2400, o.height)
        assertEquals(File("out/shots"), o.out)
    }

    @Test
    fun `every option is read`() {
        val o = ShotsOptions.parse(
            arrayOf("--out", "x/y", "--size", "320x640", "--light", "0.5, 1.5,-0.25", "--time", "2.5")
        )
        assertEquals(File("x/y"), o.out)
        assertEquals(320 to 640, o.width to o.height)
        assertEquals(listOf(0.5f, 1.5f, -0.25f), o.light)
        assertEquals(2.5f, o.time)
    }

    @Test
    fun `bad input is a readable error`() {
        for (args in listOf(
            arrayOf("--size", "big"),
            arrayOf("--size", "0x100"),
            arrayOf("--light", "1,2"),
            arrayOf("--light", "1,NaN,2"),
            arrayOf("--time", "-1"),
            arrayOf("--time"),
            arrayOf("--frobnicate")
        )) {
            val e = assertThrows<IllegalArgumentException>(args.joinToString(" ")) { ShotsOptions.parse(args) }
            assertTrue(e.message!!.isNotBlank())
        }
    }
}
