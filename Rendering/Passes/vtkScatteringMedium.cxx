#include "vtkScatteringMedium.h"

#include "Frame/Parameter.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkScatteringMedium);
vtkCxxSetObjectMacro(vtkScatteringMedium, DensityVolume, vtkImageData);

vtkScatteringMedium::~vtkScatteringMedium()
{
  this->SetDensityVolume(nullptr);
  this->SetDensityArray(nullptr);
}

vtkMTimeType vtkScatteringMedium::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->DensityVolume ? std::max(own, this->DensityVolume->GetMTime()) : own;
}

void vtkScatteringMedium::SetExtinctionMode(int mode)
{
  pss::SetParameter(this, "ExtinctionMode", mode, int(EXTINCTION_RELATIVE),
    int(EXTINCTION_ABSOLUTE), this->ExtinctionMode);
}
void vtkScatteringMedium::SetOpticalDepth(double depth)
{
  pss::SetParameter(this, "OpticalDepth", depth, 0.0, 1e4, this->OpticalDepth);
}
void vtkScatteringMedium::SetExtinction(double sigmaT)
{
  pss::SetParameter(this, "Extinction", sigmaT, 0.0, 1e6, this->Extinction);
}
void vtkScatteringMedium::SetDensityMode(int mode)
{
  pss::SetParameter(this, "DensityMode", mode, int(DENSITY_HOMOGENEOUS), int(DENSITY_VOLUME),
    this->DensityMode);
}
void vtkScatteringMedium::SetDensityScale(double scale)
{
  pss::SetParameter(this, "DensityScale", scale, 0.0, 1e30, this->DensityScale);
}
void vtkScatteringMedium::SetOutsideDensity(double density)
{
  pss::SetParameter(this, "OutsideDensity", density, 0.0, 1e30, this->OutsideDensity);
}
void vtkScatteringMedium::SetScaleHeight(double height)
{
  pss::SetParameter(this, "ScaleHeight", height, 0.0, 1e30, this->ScaleHeight);
}
void vtkScatteringMedium::SetHeightFogBase(double height)
{
  pss::SetParameter(this, "HeightFogBase", height, -1e30, 1e30, this->HeightFogBase);
}
void vtkScatteringMedium::SetHeightFogUp(double x, double y, double z)
{
  const double length = std::sqrt(x * x + y * y + z * z);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    vtkErrorMacro("HeightFogUp (" << x << ", " << y << ", " << z
                                  << ") has no direction: kept (" << this->HeightFogUp[0] << ", "
                                  << this->HeightFogUp[1] << ", " << this->HeightFogUp[2] << ")");
    return;
  }
  const double up[3] = { x / length, y / length, z / length };
  if (up[0] != this->HeightFogUp[0] || up[1] != this->HeightFogUp[1] || up[2] != this->HeightFogUp[2])
  {
    std::copy(up, up + 3, this->HeightFogUp);
    this->Modified();
  }
}
void vtkScatteringMedium::SetAlbedo(double albedo)
{
  pss::SetParameter(this, "Albedo", albedo, 0.0, 1.0, this->Albedo);
}
void vtkScatteringMedium::SetAnisotropy(double g)
{
  pss::SetParameter(this, "Anisotropy", g, -0.99, 0.99, this->Anisotropy);
}

void vtkScatteringMedium::SetVolumeShadowMode(int mode)
{
  pss::SetParameter(this, "VolumeShadowMode", mode, int(VOLUME_SHADOWS_THRESHOLD),
    int(VOLUME_SHADOWS_OFF), this->VolumeShadowMode);
}
void vtkScatteringMedium::SetVolumeShadowThreshold(double threshold)
{
  pss::SetParameter(this, "VolumeShadowThreshold", threshold, 0.001, 1.0, this->VolumeShadowThreshold);
}

void vtkScatteringMedium::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExtinctionMode: "
     << (this->ExtinctionMode == EXTINCTION_ABSOLUTE ? "Absolute" : "Relative") << "\n";
  os << indent << "OpticalDepth: " << this->OpticalDepth << "\n";
  os << indent << "Extinction: " << this->Extinction << "\n";
  static const char* const densities[] = { "homogeneous", "height fog", "volume" };
  os << indent << "DensityMode: " << densities[this->DensityMode] << "\n";
  os << indent << "ScaleHeight: " << this->ScaleHeight
     << (this->ScaleHeight > 0.0 ? "" : " (a quarter of the props' height)") << "\n";
  os << indent << "HeightFogBase: " << this->HeightFogBase << "\n";
  os << indent << "HeightFogUp: (" << this->HeightFogUp[0] << ", " << this->HeightFogUp[1] << ", "
     << this->HeightFogUp[2] << ")\n";
  os << indent << "DensityVolume: " << static_cast<void*>(this->DensityVolume) << "\n";
  os << indent << "DensityArray: " << (this->DensityArray ? this->DensityArray : "(the active scalars)")
     << "\n";
  os << indent << "DensityScale: " << this->DensityScale << "\n";
  os << indent << "OutsideDensity: " << this->OutsideDensity << "\n";
  os << indent << "Albedo: " << this->Albedo << "\n";
  os << indent << "Anisotropy: " << this->Anisotropy << "\n";
  static const char* const volumeShadows[] = { "threshold", "graded", "off" };
  os << indent << "VolumeShadowMode: " << volumeShadows[this->VolumeShadowMode] << "\n";
  os << indent << "VolumeShadowThreshold: " << this->VolumeShadowThreshold << "\n";
}
