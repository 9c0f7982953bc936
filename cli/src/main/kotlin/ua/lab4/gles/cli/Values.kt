package ua.lab4.gles.cli

import org.joml.Vector3f
import org.joml.Vector3fc

// The value types the tools' options share, each parsed in one place (picocli calls Size.parse and the
// others through Cli); a malformed value throws IllegalArgumentException with the expected form.

/**
 * A size `WxH` in whole units (pixels for pictures and windows, dp for `./lab4 screens --device`), each side
 * [MIN]..[MAX].
 */
data class Size(val width: Int, val height: Int) {
    init {
        require(width in MIN..MAX && height in MIN..MAX) { "a size wants WxH with each side $MIN-$MAX" }
    }

    override fun toString(): String = "${width}x$height"

    companion object {
        const val MIN = 16
        const val MAX = 8192

        /** `1080x2400` (or `1080X2400`). */
        fun parse(text: String): Size {
            val parts = text.trim().lowercase().split("x").map { it.trim().toIntOrNull() }
            require(parts.size == 2 && parts.all { it != null && it in MIN..MAX }) {
                "WxH wanted (each side $MIN-$MAX), got $text"
            }
            return Size(parts[0]!!, parts[1]!!)
        }
    }
}

/** A pixel `x,y`, whole numbers from 0, origin top-left. */
data class Pixel(val x: Int, val y: Int) {
    companion object {
        fun parse(text: String): Pixel {
            val parts = text.split(",").map { it.trim().toIntOrNull() }
            require(parts.size == 2 && parts.all { it != null && it >= 0 }) {
                "a pixel x,y wanted (whole numbers from 0, origin top-left), got $text"
            }
            return Pixel(parts[0]!!, parts[1]!!)
        }
    }
}

/** A colour `r,g,b`, each channel 0-1. */
data class Rgb(val rgb: Vector3fc) {
    companion object {
        fun parse(text: String): Rgb {
            val parts = text.split(",").map { it.trim().toFloatOrNull() }
            require(parts.size == 3 && parts.all { it != null && it.isFinite() && it in 0f..1f }) {
                "r,g,b wanted with each channel 0-1, got $text"
            }
            return Rgb(Vector3f(parts[0]!!, parts[1]!!, parts[2]!!))
        }
    }
}

/** A point `x,y,z` (finite numbers). */
data class Xyz(val xyz: Vector3fc) {
    companion object {
        fun parse(text: String): Xyz {
            val parts = text.split(",").map { it.trim().toFloatOrNull() }
            require(parts.size == 3 && parts.all { it != null && it.isFinite() }) { "x,y,z wanted, got $text" }
            return Xyz(Vector3f(parts[0]!!, parts[1]!!, parts[2]!!))
        }
    }
}
